# The thin `mot3d` command line: one file per sub-command.
file(GLOB MOT3D_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(mot3d ${MOT3D_CLI_SOURCES})
target_include_directories(mot3d PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mot3d PRIVATE mot3d_pipeline mot3d_debug mot3d_eval mot3d_sim mot3d_io mot3d_core CLI11::CLI11
                      nlohmann_json::nlohmann_json mot3d_warnings)
if(MOT3D_WITH_VIEWER)
  target_link_libraries(mot3d PRIVATE mot3d_viewer)
  target_compile_definitions(mot3d PRIVATE MOT3D_HAVE_VIEWER=1)
endif()
# The binary lands at the top of the build folder: build/mot3d.
set_target_properties(mot3d PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
