cmake_minimum_required(VERSION 3.20)
# C is enabled because PCL's exported VTK targets need MPI::MPI_C (see README, Build).
project(mot3d VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MOT3D_WITH_VIEWER "Build the VTK/OSMesa renderer (viewer/) and the visual commands" ON)
option(MOT3D_WITH_POINTCLOUD "Build the PCL point-cloud readers (forced on by the viewer)" ON)
if(MOT3D_WITH_VIEWER)
  set(MOT3D_WITH_POINTCLOUD ON CACHE BOOL "" FORCE)
endif()
set(MOT3D_GL "OSMESA" CACHE STRING "Headless GL context for the viewer: OSMESA or EGL")
set_property(CACHE MOT3D_GL PROPERTY STRINGS OSMESA EGL)
option(MOT3D_WITH_PYTHON "Build the Python package (python/) when pybind11, Python 3 and numpy are found" ON)
option(MOT3D_BUILD_TESTS "Build the GoogleTest suites" ON)
option(MOT3D_BUILD_BENCH "Build the Google Benchmark programs (bench/)" OFF)
option(MOT3D_SANITIZE "AddressSanitizer + UndefinedBehaviorSanitizer (+ float-cast-overflow) on every target" OFF)
option(MOT3D_FUZZ "libFuzzer targets for every parser (clang only; see scripts/fuzz.sh)" OFF)
if(MOT3D_BUILD_TESTS)
  enable_testing()  # before python/, which registers its tests too
endif()

# Sanitizers: any report aborts (no recovery), so a test that triggers one fails.
# float-cast-overflow is not part of GCC's `undefined` group and is named on its own.
if(MOT3D_SANITIZE OR MOT3D_FUZZ)
  set(MOT3D_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                            -fno-omit-frame-pointer)
  set(MOT3D_SANITIZER_LINK_FLAGS -fsanitize=address,undefined,float-cast-overflow)
  add_compile_options(${MOT3D_SANITIZER_FLAGS})
  add_link_options(${MOT3D_SANITIZER_LINK_FLAGS})
  # Eigen stops trusting glibc's malloc alignment when __SANITIZE_ADDRESS__ is defined and
  # then frees its aligned blocks through handmade_aligned_free (offset byte before the
  # block). Debian's libpcl is not instrumented and allocates the same objects
  # (PointCloud<...>::points, aligned_allocator) with plain malloc: a cloud filled by libpcl
  # and destroyed in our code is a heap-buffer-overflow and a free of a wrong pointer
  # (tests Odometry.*, RunCli.*). Keep Eigen's non-sanitized choice so both sides agree;
  # ASan's malloc, which libpcl uses too, returns 16-byte aligned blocks on x86-64.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(MOT3D_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MOT3D_FUZZ needs clang (CXX=clang++-14); see scripts/fuzz.sh")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(GNUInstallDirs)
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/Mot3dLibrary.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)

# Warnings for our own targets only (never -ffast-math: the evaluator reproduces
# floating-point behaviour of the reference exactly).
add_library(mot3d_warnings INTERFACE)
target_compile_options(mot3d_warnings INTERFACE -Wall -Wextra)

# Where tests and benchmarks look for the shared real data (skipped when absent).
set(MOT3D_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Folder with data/ and reference/")

add_subdirectory(src/core)
add_subdirectory(src/io)
add_subdirectory(src/eval)
add_subdirectory(src/debug)
add_subdirectory(src/sim)
add_subdirectory(src/pipeline)
if(MOT3D_WITH_POINTCLOUD)
  add_subdirectory(src/pointcloud)       # PCD/PLY/BIN readers (PCL)
  add_subdirectory(src/detect)           # PCL detector and odometry
  add_subdirectory(src/lidar)            # clouds -> detections -> tracks (mot3d detect, run)
endif()
if(MOT3D_WITH_VIEWER)
  add_subdirectory(viewer)
endif()
add_subdirectory(src/cli)
if(MOT3D_WITH_PYTHON)
  add_subdirectory(python)  # skipped with a message when pybind11 or Python is missing
endif()

if(MOT3D_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(MOT3D_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MOT3D_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(cmake/Mot3dInstall.cmake)
