# Point clouds -> detections -> odometry -> tracks (`mot3d detect`, `mot3d run`), in memory. A library
# of its own, include/lidar/, so that the dataset pipelines (and the `mot3d` executable)
# need no PCL; the renderer is passed in as a frame sink.
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mot3d_add_library(lidar SOURCES ${_srcs} PUBLIC mot3d_pipeline mot3d_detect mot3d_pointcloud)
