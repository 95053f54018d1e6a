# Readers and writers, one file per format, the dataset layout and the sequence model.
# Reading point-cloud contents (PCL) is a separate library, src/pointcloud, so that only
# programs that read clouds load PCL. yaml-cpp is public: the strict YAML reader (yaml_reader.hpp) hands yaml-cpp nodes to the layers above.
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(simdjson REQUIRED)  # nuScenes tables and submissions (streamed, On-Demand)
mot3d_add_library(io SOURCES ${_srcs} PUBLIC mot3d_core yaml-cpp PRIVATE nlohmann_json::nlohmann_json simdjson::simdjson)
