# The tracker core: pure C++17 + Eigen. No file I/O, PCL, VTK or YAML here.
file(GLOB_RECURSE MOT3D_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mot3d_core STATIC ${MOT3D_CORE_SOURCES})
target_include_directories(mot3d_core PUBLIC ${PROJECT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mot3d_core PUBLIC Eigen3::Eigen PRIVATE mot3d_warnings)
