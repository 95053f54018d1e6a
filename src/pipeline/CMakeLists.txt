# Chains of stages over a dataset (detect -> odometry -> track -> export). Above io, eval,
# sim and detect; below the viewer and the CLI, so the renderer is passed in as a function.
file(GLOB MOT3D_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mot3d_pipeline STATIC ${MOT3D_PIPELINE_SOURCES})
target_include_directories(mot3d_pipeline PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(mot3d_pipeline PUBLIC mot3d_detect mot3d_pointcloud mot3d_io mot3d_core PRIVATE mot3d_warnings)
