# Synthetic LiDAR scenes with ground truth: scenario, ray caster, detector model.
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mot3d_add_library(sim SOURCES ${_srcs} PUBLIC mot3d_io PRIVATE nlohmann_json::nlohmann_json yaml-cpp)
