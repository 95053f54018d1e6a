# Failure finding from the association trace and the evaluator's per-frame matches.
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mot3d_add_library(debug SOURCES ${_srcs} PUBLIC mot3d_eval PRIVATE nlohmann_json::nlohmann_json)
