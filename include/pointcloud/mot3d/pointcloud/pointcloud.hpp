// Point clouds as plain arrays, with readers for the common LiDAR file formats.
// This header is PCL-free on purpose: only src/pointcloud/pcl_formats.cpp includes PCL,
// so everything else (renderer, simulator, detectors) compiles quickly.
#pragma once

#include "mot3d/io/cloud_files.hpp"

#include <Eigen/Geometry>

#include <cstddef>
#include <string>
#include <vector>

namespace mot3d::pointcloud {

/// Structure of arrays, one entry per point. Coordinates in metres, in the frame the
/// file was written in (for LiDAR: x forward, y left, z up).
struct PointCloud {
  std::vector<float> x, y, z;
  std::vector<float> intensity;  ///< same length as x; 0 when the file has none
  bool has_intensity = false;
  std::size_t dropped_non_finite = 0;  ///< points skipped by the reader (NaN/inf coordinates)

  std::size_t size() const { return x.size(); }
  bool empty() const { return x.empty(); }
  void reserve(std::size_t n);
  void push_back(float px, float py, float pz, float pi);
};

using io::PointCloudFormat;  // format rules by name live in io (cloud_files.hpp)
using io::point_cloud_format_from_name;
using io::is_point_cloud_file;

/// Reads a cloud. Points with a non-finite coordinate are dropped (PCD marks invalid
/// returns with NaN) and counted in dropped_non_finite; an empty, truncated or malformed
/// file throws ParseError naming the file.
PointCloud read_point_cloud(const std::string& path, PointCloudFormat format = PointCloudFormat::Auto);
PointCloud read_kitti_bin(const std::string& path);
PointCloud read_nuscenes_bin(const std::string& path);
PointCloud read_pcd(const std::string& path);
PointCloud read_ply(const std::string& path);

/// PCD encodings for write_pcd (tests, simulator output).
enum class PcdEncoding { Ascii, Binary, BinaryCompressed };
/// Writes x y z intensity as a PCD file, atomically.
void write_pcd(const std::string& path, const PointCloud& cloud, PcdEncoding encoding);
/// Writes float32 x y z intensity (KITTI velodyne layout), atomically.
void write_kitti_bin(const std::string& path, const PointCloud& cloud);

/// One point per occupied voxel of edge `leaf_m` metres: the centroid of its points
/// (intensity averaged too). Output order follows the first point of each voxel, so the
/// result is deterministic. leaf_m <= 0 returns the input unchanged. Points with a NaN, or
/// more than 2^20 leaves from the origin on an axis (10 km at 1 cm), are dropped.
PointCloud voxel_downsample(const PointCloud& cloud, float leaf_m);

/// Keeps points whose horizontal range sqrt(x^2 + y^2) lies in [min_range_m, max_range_m]
/// and whose z lies in [min_z_m, max_z_m].
struct CropBox {
  float min_range_m = 0.0f;
  float max_range_m = 1e30f;
  float min_z_m = -1e30f;
  float max_z_m = 1e30f;
};
PointCloud crop(const PointCloud& cloud, const CropBox& box);

/// crop() into two clouds in one pass: the kept points with z >= split_z_m (metres) go to
/// `above`, the rest to `below` (e.g. a registration's structure and its ground).
struct HeightSplit {
  PointCloud above, below;
};
HeightSplit crop_split(const PointCloud& cloud, const CropBox& box, float split_z_m);

/// Moves every point by `to_from_cloud` (e.g. io::scene_from_sensor); identity: untouched.
void transform(PointCloud& cloud, const Eigen::Isometry3d& to_from_cloud);

}  // namespace mot3d::pointcloud
