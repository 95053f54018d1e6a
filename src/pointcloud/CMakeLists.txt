# Point-cloud readers. PCL is needed only for PCD and PLY (pcl_formats.cpp, the single
# translation unit that includes PCL headers); the raw formats and filters are plain C++.
# VTK's exported MPI target needs MPI::MPI_C before PCL is found.
find_package(MPI COMPONENTS C QUIET)
find_package(PCL 1.10 REQUIRED COMPONENTS common io)

mot3d_add_library(pointcloud SOURCES raw_formats.cpp interleaved.cpp filters.cpp pcd_header.cpp ply_header.cpp pcl_formats.cpp
                  PUBLIC mot3d_io)
# PCL's include paths and definitions only for the PCL translation unit. /usr/include is
# dropped: other targets mark it as a system folder, and `-isystem /usr/include` breaks
# libstdc++'s #include_next.
set(MOT3D_PCL_INCLUDE_DIRS ${PCL_INCLUDE_DIRS})
list(REMOVE_ITEM MOT3D_PCL_INCLUDE_DIRS /usr/include)
set_source_files_properties(pcl_formats.cpp PROPERTIES
  INCLUDE_DIRECTORIES "${MOT3D_PCL_INCLUDE_DIRS}"
  COMPILE_DEFINITIONS "DISABLE_PCAP;DISABLE_PNG")
# Link the two PCL shared libraries by file, not through the pcl_io target: its link
# interface lists every VTK module PCL was built with (Qt, RenderingOpenGL2 -> libGL),
# which would put GL into programs that only read files and upset the OSMesa link order.
target_link_libraries(mot3d_pointcloud PRIVATE $<TARGET_FILE:pcl_io> $<TARGET_FILE:pcl_common>)
