# Readers and writers, one file per format. Point clouds (PCL) are a separate
# target so that only one translation unit pays for PCL's headers.
file(GLOB MOT3D_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mot3d_io STATIC ${MOT3D_IO_SOURCES})
target_include_directories(mot3d_io PUBLIC ${PROJECT_SOURCE_DIR}/include
                                    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
find_package(simdjson REQUIRED)  # nuScenes tables and submissions (streamed, On-Demand)
target_link_libraries(mot3d_io PUBLIC mot3d_core PRIVATE nlohmann_json::nlohmann_json yaml-cpp simdjson::simdjson
                      mot3d_warnings)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/pointcloud/CMakeLists.txt)
  add_subdirectory(pointcloud)
endif()
