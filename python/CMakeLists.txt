# The Python package `mot3d`: a pybind11 extension (_mot3d) over the C++ libraries plus
# thin Python modules. Built into <build>/python/mot3d, so that PYTHONPATH=<build>/python
# imports it; installed under the prefix's dist-packages (Debian) or site-packages.

if(MOT3D_SANITIZE OR MOT3D_FUZZ)
  # An instrumented extension loads only with the sanitizer runtime preloaded into python3.
  message(STATUS "mot3d python: skipped in sanitizer/fuzz builds")
  return()
endif()

# The tests and the package need numpy at run time (pybind11's numpy support needs no
# headers), so pick an interpreter that has it: a python3 earlier on PATH (pyenv, conda)
# often lacks Debian's numpy, and /usr/bin/python3 has it after install-deps.
if(NOT Python3_EXECUTABLE)
  find_program(_py_on_path NAMES python3 NO_CACHE)
  foreach(_py ${_py_on_path} /usr/bin/python3)
    if(EXISTS "${_py}")
      execute_process(COMMAND "${_py}" -c "import numpy" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
      if(_rc EQUAL 0)
        set(Python3_EXECUTABLE "${_py}" CACHE FILEPATH "Python interpreter of the mot3d package")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "mot3d python: skipped (needs python3-dev, pybind11-dev and numpy; scripts/install-deps.sh)")
  return()
endif()
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy" RESULT_VARIABLE _numpy_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT _numpy_rc EQUAL 0)
  message(STATUS "mot3d python: skipped (${Python3_EXECUTABLE} has no numpy)")
  return()
endif()

set(MOT3D_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/mot3d)
set(_sources src/module.cpp src/arrays.cpp src/config.cpp src/tracker.cpp src/io.cpp src/eval.cpp)
if(MOT3D_WITH_VIEWER)
  list(APPEND _sources src/render.cpp)
endif()
pybind11_add_module(_mot3d ${_sources})
target_include_directories(_mot3d PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(_mot3d PRIVATE mot3d_pipeline mot3d_warnings)
target_compile_definitions(_mot3d PRIVATE MOT3D_VERSION="${PROJECT_VERSION}")
if(MOT3D_WITH_POINTCLOUD)
  target_link_libraries(_mot3d PRIVATE mot3d_pointcloud)
  target_compile_definitions(_mot3d PRIVATE MOT3D_PY_WITH_POINTCLOUD=1)
endif()
if(MOT3D_WITH_VIEWER)
  target_link_libraries(_mot3d PRIVATE mot3d_viewer)
  target_compile_definitions(_mot3d PRIVATE MOT3D_PY_WITH_VIEWER=1)
endif()
set_target_properties(_mot3d PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MOT3D_PYTHON_PACKAGE_DIR})

# The pure-Python part is copied next to the extension at build time.
file(GLOB _py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mot3d/*.py ${CMAKE_CURRENT_SOURCE_DIR}/mot3d/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/mot3d/py.typed)
set(_py_outputs "")
foreach(_f ${_py_files})
  get_filename_component(_name ${_f} NAME)
  add_custom_command(OUTPUT ${MOT3D_PYTHON_PACKAGE_DIR}/${_name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_f} ${MOT3D_PYTHON_PACKAGE_DIR}/${_name}
                     DEPENDS ${_f} VERBATIM)
  list(APPEND _py_outputs ${MOT3D_PYTHON_PACKAGE_DIR}/${_name})
endforeach()
add_custom_target(mot3d_python ALL DEPENDS ${_py_outputs} _mot3d)

# Install folder, relative to the prefix: Debian's dist-packages when the interpreter is
# Debian's, else the standard site-packages layout.
if(NOT MOT3D_PYTHON_INSTALL_DIR)
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c
    "import os, sysconfig as s; n = 'deb_system' if 'deb_system' in s.get_scheme_names() else 'posix_prefix'; print(os.path.relpath(s.get_path('platlib', n, vars={'base': '/', 'platbase': '/'}), '/'))"
    OUTPUT_VARIABLE _py_install_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(MOT3D_PYTHON_INSTALL_DIR "${_py_install_dir}" CACHE STRING "Where `cmake --install` puts the mot3d package, relative to the prefix")
endif()
install(TARGETS _mot3d LIBRARY DESTINATION ${MOT3D_PYTHON_INSTALL_DIR}/mot3d)
install(FILES ${_py_files} DESTINATION ${MOT3D_PYTHON_INSTALL_DIR}/mot3d)
message(STATUS "mot3d python: ${Python3_EXECUTABLE} (${Python3_VERSION}), installs to <prefix>/${MOT3D_PYTHON_INSTALL_DIR}/mot3d")

if(MOT3D_BUILD_TESTS)
  # One ctest per file; pytest's exit status 5 (nothing collected) fails the test too.
  file(GLOB _py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(_t ${_py_tests})
    get_filename_component(_name ${_t} NAME_WE)
    add_test(NAME python.${_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${_t}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.${_name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MOT3D_CLI=$<TARGET_FILE:mot3d>;MOT3D_SHARED_DIR=${MOT3D_SHARED_DIR};MOT3D_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
