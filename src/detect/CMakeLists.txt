# Point-cloud detector and LiDAR odometry on PCL. Like io's point-cloud target, PCL is
# linked by library file, not through its exported targets (which pull in VTK and GL).
find_package(MPI COMPONENTS C QUIET)
find_package(PCL 1.10 REQUIRED COMPONENTS common kdtree search filters sample_consensus segmentation registration)

mot3d_add_library(detect SOURCES detector.cpp box_fit.cpp classify.cpp ground.cpp ground_ransac.cpp
                  ground_morphological.cpp cluster.cpp fragments.cpp odometry.cpp PUBLIC mot3d_pointcloud)
set(_pcl_inc ${PCL_INCLUDE_DIRS})
list(REMOVE_ITEM _pcl_inc /usr/include)  # see src/pointcloud/CMakeLists.txt
target_include_directories(mot3d_detect PRIVATE ${_pcl_inc})
target_compile_definitions(mot3d_detect PRIVATE DISABLE_PCAP DISABLE_PNG)
target_link_libraries(mot3d_detect PRIVATE
  $<TARGET_FILE:pcl_registration> $<TARGET_FILE:pcl_segmentation> $<TARGET_FILE:pcl_features>
  $<TARGET_FILE:pcl_sample_consensus> $<TARGET_FILE:pcl_filters> $<TARGET_FILE:pcl_search>
  $<TARGET_FILE:pcl_kdtree> $<TARGET_FILE:pcl_octree> $<TARGET_FILE:pcl_common>)
# FLANN (PCL's kd-tree, used directly by the clustering: src/detect/cluster.cpp) is header-only
# here, but its index classes carry serialisation code that needs LZ4.
find_library(MOT3D_LZ4_LIBRARY lz4 REQUIRED)
target_link_libraries(mot3d_detect PRIVATE ${MOT3D_LZ4_LIBRARY})
