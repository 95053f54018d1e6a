# The layering is enforced by the build: each library exports only include/<layer>/, so
# a header of a layer above is not found. Each check compiles one include against one
# library and must fail with "No such file" for that very header; the positive controls
# (built with everything) show the same library does see its own headers.
set(_checks
  "core|mot3d/io/kitti.hpp"
  "core|mot3d/eval.hpp"
  "io|mot3d/eval.hpp"
  "io|mot3d/sim/simulator.hpp"
  "io|mot3d/pointcloud/pointcloud.hpp"
  "io|mot3d/pipeline/demo.hpp"
  "eval|mot3d/sim/simulator.hpp"
  "eval|mot3d/debug/failures.hpp"
  "sim|mot3d/eval.hpp"
  "sim|mot3d/debug/failures.hpp"
  "debug|mot3d/pipeline/demo.hpp"
  "debug|mot3d/viewer/renderer.hpp"
  "pipeline|mot3d/viewer/renderer.hpp"
  "pipeline|mot3d/pointcloud/pointcloud.hpp"
  "pipeline|mot3d/lidar/run.hpp")
# With point clouds: the PCL layers sit beside the dataset pipelines, below the viewer.
if(TARGET mot3d_pointcloud)
  list(APPEND _checks "pointcloud|mot3d/detect/detector.hpp" "pointcloud|mot3d/eval.hpp"
                      "pointcloud|mot3d/lidar/run.hpp" "detect|mot3d/lidar/run.hpp"
                      "detect|mot3d/pipeline/track_sequence.hpp" "detect|mot3d/eval.hpp"
                      "lidar|mot3d/viewer/renderer.hpp")
endif()
# The viewer only draws: it sees the sequence model and clouds, not evaluation, failure
# finding, detection or the pipelines; its scene layer sees neither the VTK backend nor the
# media writers, which see no backend.
if(TARGET mot3d_viewer)
  list(APPEND _checks "viewer|mot3d/debug/failures.hpp" "viewer|mot3d/eval.hpp" "viewer|mot3d/pipeline/demo.hpp"
                      "viewer|mot3d/lidar/run.hpp" "viewer|mot3d/detect/detector.hpp"
                      "scene|mot3d/viewer/renderer.hpp" "scene|mot3d/viewer/render_job.hpp" "scene|mot3d/eval.hpp"
                      "scene|mot3d/media/encode.hpp" "media|mot3d/viewer/renderer.hpp" "media|mot3d/viewer/render_job.hpp")
endif()
set(_controls "core|mot3d/tracker.hpp" "io|mot3d/io/kitti.hpp" "eval|mot3d/eval.hpp" "sim|mot3d/sim/simulator.hpp"
              "debug|mot3d/debug/failures.hpp" "pipeline|mot3d/pipeline/demo.hpp")
if(TARGET mot3d_pointcloud)
  list(APPEND _controls "pointcloud|mot3d/pointcloud/pointcloud.hpp" "detect|mot3d/detect/detector.hpp"
                        "lidar|mot3d/lidar/run.hpp")
endif()
if(TARGET mot3d_viewer)
  list(APPEND _controls "viewer|mot3d/viewer/renderer.hpp" "scene|mot3d/scene/scene.hpp"
                        "media|mot3d/media/encode.hpp")
endif()

set(_i 0)
foreach(_c ${_controls})
  string(REPLACE "|" ";" _p "${_c}")
  list(GET _p 0 _layer)
  list(GET _p 1 _header)
  set(_src ${CMAKE_CURRENT_BINARY_DIR}/control_${_i}.cpp)
  file(WRITE ${_src} "#include \"${_header}\"\n")
  add_library(layering_control_${_i} OBJECT ${_src})
  target_link_libraries(layering_control_${_i} PRIVATE mot3d_${_layer})
  math(EXPR _i "${_i} + 1")
endforeach()

set(_i 0)
foreach(_c ${_checks})
  string(REPLACE "|" ";" _p "${_c}")
  list(GET _p 0 _layer)
  list(GET _p 1 _header)
  set(_src ${CMAKE_CURRENT_BINARY_DIR}/violation_${_i}.cpp)
  file(WRITE ${_src} "// mot3d_${_layer} must not see ${_header}\n#include \"${_header}\"\n")
  add_library(layering_violation_${_i} OBJECT EXCLUDE_FROM_ALL ${_src})
  target_link_libraries(layering_violation_${_i} PRIVATE mot3d_${_layer})
  string(REPLACE "/" "_" _name "${_header}")
  add_test(NAME layering.${_layer}_cannot_include_${_name}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target layering_violation_${_i})
  string(REPLACE "." "\\." _re "${_header}")
  set_tests_properties(layering.${_layer}_cannot_include_${_name} PROPERTIES
    PASS_REGULAR_EXPRESSION "${_re}: No such file or directory" RESOURCE_LOCK build_tree TIMEOUT 120)
  math(EXPR _i "${_i} + 1")
endforeach()
