# Chains of the layers below: track a dataset, the demo (simulate -> track -> evaluate,
# rendering through a callback so that this library needs neither VTK nor PCL).
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mot3d_add_library(pipeline SOURCES ${_srcs} PUBLIC mot3d_debug mot3d_sim mot3d_eval mot3d_io)
