// Voxel-grid downsampling and range cropping on the plain PointCloud arrays.
// Written here rather than with pcl::VoxelGrid: no PCL headers to compile, no int32
// index overflow on large extents, and a deterministic output order.
#include "mot3d/io/pointcloud.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace mot3d::io {

namespace {

// 21 bits per axis: voxels up to 2^20 apart on each side of 0 get distinct keys
// (10 km at a 1 cm leaf), which covers any LiDAR frame.
std::uint64_t voxel_key(float x, float y, float z, float inv_leaf) {
  constexpr std::uint64_t mask = (1u << 21) - 1;
  const auto ix = static_cast<std::int64_t>(std::floor(x * inv_leaf));
  const auto iy = static_cast<std::int64_t>(std::floor(y * inv_leaf));
  const auto iz = static_cast<std::int64_t>(std::floor(z * inv_leaf));
  return ((static_cast<std::uint64_t>(ix) & mask) << 42) | ((static_cast<std::uint64_t>(iy) & mask) << 21) |
         (static_cast<std::uint64_t>(iz) & mask);
}

}  // namespace

PointCloud voxel_downsample(const PointCloud& cloud, float leaf_m) {
  if (!(leaf_m > 0.0f) || cloud.empty()) return cloud;
  const float inv = 1.0f / leaf_m;
  std::unordered_map<std::uint64_t, std::uint32_t> slot;
  slot.reserve(cloud.size());
  std::vector<double> sx, sy, sz, si;
  std::vector<std::uint32_t> count;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto [it, inserted] =
        slot.emplace(voxel_key(cloud.x[i], cloud.y[i], cloud.z[i], inv), static_cast<std::uint32_t>(count.size()));
    if (inserted) {
      sx.push_back(0), sy.push_back(0), sz.push_back(0), si.push_back(0), count.push_back(0);
    }
    const std::uint32_t s = it->second;
    sx[s] += cloud.x[i];
    sy[s] += cloud.y[i];
    sz[s] += cloud.z[i];
    si[s] += cloud.intensity[i];
    ++count[s];
  }
  PointCloud out;
  out.has_intensity = cloud.has_intensity;
  out.dropped_non_finite = cloud.dropped_non_finite;
  out.reserve(count.size());
  for (std::size_t s = 0; s < count.size(); ++s) {
    const double n = count[s];
    out.push_back(static_cast<float>(sx[s] / n), static_cast<float>(sy[s] / n), static_cast<float>(sz[s] / n),
                  static_cast<float>(si[s] / n));
  }
  return out;
}

PointCloud crop(const PointCloud& cloud, const CropBox& box) {
  PointCloud out;
  out.has_intensity = cloud.has_intensity;
  out.dropped_non_finite = cloud.dropped_non_finite;
  out.reserve(cloud.size());
  const float r2min = box.min_range_m * box.min_range_m;
  const float r2max = box.max_range_m * box.max_range_m;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float r2 = cloud.x[i] * cloud.x[i] + cloud.y[i] * cloud.y[i];
    if (r2 < r2min || r2 > r2max || cloud.z[i] < box.min_z_m || cloud.z[i] > box.max_z_m) continue;
    out.push_back(cloud.x[i], cloud.y[i], cloud.z[i], cloud.intensity[i]);
  }
  return out;
}

}  // namespace mot3d::io
