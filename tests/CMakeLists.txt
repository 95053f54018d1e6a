find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per module folder (tests/<module>/*.cpp), discovered by ctest.
function(mot3d_add_test_suite name)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT _srcs)
    return()
  endif()
  add_executable(test_${name} ${_srcs})
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common
                             ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/src/core)
  target_link_libraries(test_${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main mot3d_warnings)
  target_compile_definitions(test_${name} PRIVATE
    MOT3D_SHARED_DIR="${MOT3D_SHARED_DIR}"
    MOT3D_BINARY="$<TARGET_FILE:mot3d>"
    MOT3D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

mot3d_add_test_suite(core mot3d_core)
mot3d_add_test_suite(io mot3d_pointcloud mot3d_io mot3d_core)
mot3d_add_test_suite(eval mot3d_pipeline mot3d_eval mot3d_io mot3d_core)
mot3d_add_test_suite(debug mot3d_pipeline mot3d_debug mot3d_eval mot3d_io mot3d_core)
mot3d_add_test_suite(sim mot3d_sim mot3d_io mot3d_core)
mot3d_add_test_suite(cli mot3d_io mot3d_core)
mot3d_add_test_suite(pipeline mot3d_pipeline nlohmann_json::nlohmann_json)
if(MOT3D_WITH_POINTCLOUD)
  mot3d_add_test_suite(detect mot3d_lidar mot3d_detect mot3d_sim mot3d_eval mot3d_io mot3d_core
                       nlohmann_json::nlohmann_json)
  # bench/sim_run_eval.sh (simulate, run, eval --max-range) on six frames of one scene.
  add_test(NAME cli.sim_run_eval COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sim_run_eval_test.sh $<TARGET_FILE:mot3d>
           ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.sim_run_eval PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()
if(MOT3D_WITH_VIEWER)
  # Each cloud opened once and no output read back, traced with strace (a rendered run).
  add_test(NAME lidar.run_reads_each_cloud_once COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lidar/run_reads_once.sh $<TARGET_FILE:mot3d>)
  set_tests_properties(lidar.run_reads_each_cloud_once PROPERTIES TIMEOUT 300)
  # `mot3d render --help` answered without loading the renderer (strace).
  add_test(NAME cli.render_help_loads_no_renderer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_help_test.sh $<TARGET_FILE:mot3d>)
  # --shard I/N parts of track, detect and render merged into one run's files; bad merges refused.
  add_test(NAME cli.shard_merge COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/shard_merge_test.sh $<TARGET_FILE:mot3d>
           ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.shard_merge PROPERTIES TIMEOUT 300)
  # examples/slurm/ on a real one-node Slurm (scripts/slurm-local.sh); skipped (77) without
  # slurm-wlm and munge. One cluster at a time: they share the machine's two cores.
  foreach(_slurm examples crossval_sweep)
    add_test(NAME slurm.${_slurm} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/${_slurm}_test.sh $<TARGET_FILE:mot3d>
             ${PROJECT_SOURCE_DIR})
    set_tests_properties(slurm.${_slurm} PROPERTIES TIMEOUT 400 SKIP_RETURN_CODE 77 RESOURCE_LOCK slurm)
  endforeach()
  # The scene layer alone: these tests must build and pass without VTK or GL.
  mot3d_add_test_suite(scene mot3d_scene mot3d_io mot3d_core)
  # Nothing of VTK or GL is linked by the scene layer itself, and no GL at all is loaded
  # (PCL's own file readers pull in VTK's IO libraries, which draw nothing).
  add_test(NAME scene.links_no_vtk COMMAND sh -c "readelf -d '$<TARGET_FILE:test_scene>' | grep NEEDED | grep -iE 'vtk|OSMesa|libGL|libEGL' && exit 1; ldd '$<TARGET_FILE:test_scene>' | grep -E 'OSMesa|libGL|libEGL|OpenGL2' && exit 1; exit 0")
  mot3d_add_test_suite(viewer mot3d_viewer mot3d_io mot3d_core)
  # Videos and PNGs are decoded back with FFmpeg's libraries (tests/viewer/media_util.cpp).
  target_link_libraries(test_viewer PRIVATE PkgConfig::MOT3D_FFMPEG)
endif()
add_subdirectory(layering)
add_subdirectory(install)
# Every docs/…, bench/… or README page (and #section) that a tracked file names exists.
add_test(NAME docs.links COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_links.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.links PROPERTIES TIMEOUT 60)
