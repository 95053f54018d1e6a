# The thin `mot3d` command line: one file per sub-command. The executable links no VTK,
# OSMesa or PCL: the sub-commands that read clouds or draw live in the plugin
# libmot3d_visual.so, loaded with dlopen only when one of them runs (visual_commands.hpp).
add_executable(mot3d main.cpp visual_loader.cpp track_command.cpp eval_command.cpp simulate_command.cpp
               inspect_command.cpp compare_command.cpp crossval_command.cpp merge_command.cpp)
target_include_directories(mot3d PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mot3d PRIVATE mot3d_pipeline CLI11::CLI11 nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS}
                      mot3d_warnings)
# The binary and the plugin land at the top of the build folder: build/mot3d.
set_target_properties(mot3d PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS mot3d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The plugin: detect and run with point clouds (PCL); render, demo, plot, figure and
# inspect --frame only with the viewer (without it they say so).
if(MOT3D_WITH_POINTCLOUD)
  set(_plugin_srcs visual_plugin.cpp detect_command.cpp run_command.cpp)
  set(_plugin_libs mot3d_lidar mot3d_pipeline)
  if(MOT3D_WITH_VIEWER)
    list(APPEND _plugin_srcs render_command.cpp render_options.cpp demo_command.cpp inspect_command.cpp plot_command.cpp
         figure_command.cpp)
    list(PREPEND _plugin_libs mot3d_viewer mot3d_debug)
  endif()
  add_library(mot3d_visual MODULE ${_plugin_srcs})
  target_include_directories(mot3d_visual PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(MOT3D_WITH_VIEWER)
    target_compile_definitions(mot3d_visual PRIVATE MOT3D_HAVE_VIEWER=1)
  endif()
  target_link_libraries(mot3d_visual PRIVATE ${_plugin_libs} CLI11::CLI11 mot3d_warnings)
  set_target_properties(mot3d_visual PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
                        CXX_VISIBILITY_PRESET hidden)
  add_dependencies(mot3d mot3d_visual)
  if(MOT3D_WITH_VIEWER)
    # `mot3d render --help` is answered here, without loading the plugin: the options need
    # the viewer's headers (plain data), not its libraries.
    target_sources(mot3d PRIVATE render_options.cpp)
    target_compile_definitions(mot3d PRIVATE MOT3D_RENDER_HELP=1)
    foreach(_lib mot3d_viewer mot3d_scene mot3d_media mot3d_pointcloud)
      target_include_directories(mot3d PRIVATE $<TARGET_PROPERTY:${_lib},INTERFACE_INCLUDE_DIRECTORIES>)
    endforeach()
  endif()
  install(TARGETS mot3d_visual LIBRARY DESTINATION lib/mot3d)  # where visual_loader.cpp looks
endif()
