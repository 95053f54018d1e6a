# The tracker core: pure C++17 + Eigen. No file I/O, PCL, VTK or YAML here.
file(GLOB_RECURSE _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mot3d_add_library(core SOURCES ${_srcs} PUBLIC Eigen3::Eigen)
