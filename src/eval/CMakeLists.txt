# KITTI-protocol CLEAR MOT, sAMOTA/AMOTA and HOTA. Depends on io, never on the viewer.
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mot3d_add_library(eval SOURCES ${_srcs} PUBLIC mot3d_io PRIVATE nlohmann_json::nlohmann_json)
# The reference numbers depend on exact double rounding (track-score re-averaging):
# no fused multiply-add contraction, and never -ffast-math.
target_compile_options(mot3d_eval PRIVATE -ffp-contract=off)
