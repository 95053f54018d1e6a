# Dataset pipelines: track a whole dataset (reads through io, runs the core tracker).
# Above io/eval, below the CLI.
file(GLOB MOT3D_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mot3d_pipeline STATIC ${MOT3D_PIPELINE_SOURCES})
target_include_directories(mot3d_pipeline PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mot3d_pipeline PUBLIC mot3d_io mot3d_core PRIVATE mot3d_warnings)
