// Headerless float32 formats (KITTI velodyne .bin, nuScenes .pcd.bin), the format
// dispatch and the PointCloud helpers. No PCL here.
#include "mot3d/io/atomic_file.hpp"
#include "mot3d/io/errors.hpp"
#include "mot3d/io/input_file.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/pointcloud/pointcloud.hpp"
#include "mot3d/strings.hpp"

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace mot3d::pointcloud {

using io::ParseError;
using io::AtomicFile;
using io::read_input_file;
namespace limits = io::limits;

void PointCloud::reserve(std::size_t n) {
  x.reserve(n);
  y.reserve(n);
  z.reserve(n);
  intensity.reserve(n);
}

void PointCloud::push_back(float px, float py, float pz, float pi) {
  x.push_back(px);
  y.push_back(py);
  z.push_back(pz);
  intensity.push_back(pi);
}

namespace {


std::string read_binary_file(const std::string& path, std::size_t record) {
  std::string data = read_input_file(path, limits::kMaxCloudPoints * record);
  if (data.empty()) throw ParseError(path, 0, "empty point cloud file (0 bytes)");
  return data;
}

// `floats_per_point` float32 values per point, x y z intensity first.
PointCloud read_float_records(const std::string& path, std::size_t floats_per_point, const char* layout) {
  const std::size_t record = floats_per_point * sizeof(float);
  const std::string data = read_binary_file(path, record);
  if (data.size() % record != 0)
    throw ParseError(path, 0, "file size " + std::to_string(data.size()) + " bytes is not a multiple of " +
                                  std::to_string(record) + " (" + layout + "): truncated or not this format");
  const std::size_t n = data.size() / record;
  PointCloud cloud;
  cloud.has_intensity = true;
  cloud.reserve(n);
  float v[5];
  for (std::size_t i = 0; i < n; ++i) {
    std::memcpy(v, data.data() + i * record, 4 * sizeof(float));
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) {
      ++cloud.dropped_non_finite;
      continue;
    }
    cloud.push_back(v[0], v[1], v[2], std::isfinite(v[3]) ? v[3] : 0.0f);
  }
  return cloud;
}

}  // namespace

PointCloud read_kitti_bin(const std::string& path) {
  return read_float_records(path, 4, "float32 x y z intensity");
}

PointCloud read_nuscenes_bin(const std::string& path) {
  return read_float_records(path, 5, "float32 x y z intensity ring");
}

PointCloud read_point_cloud(const std::string& path, PointCloudFormat format) {
  if (format == PointCloudFormat::Auto) format = io::point_cloud_format_from_name(path);
  switch (format) {
    case PointCloudFormat::Pcd: return read_pcd(path);
    case PointCloudFormat::KittiBin: return read_kitti_bin(path);
    case PointCloudFormat::NuScenesBin: return read_nuscenes_bin(path);
    case PointCloudFormat::Ply: return read_ply(path);
    case PointCloudFormat::Auto: break;
  }
  throw ParseError(path, 0, "unknown point cloud format (expected .pcd, .bin, .pcd.bin or .ply)");
}

void write_kitti_bin(const std::string& path, const PointCloud& cloud) {
  AtomicFile file(path, /*binary=*/true);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float v[4] = {cloud.x[i], cloud.y[i], cloud.z[i], cloud.intensity[i]};
    file.stream().write(reinterpret_cast<const char*>(v), sizeof(v));
  }
  file.commit();
}

}  // namespace mot3d::pointcloud
