// Voxel-grid downsampling and range cropping on the plain PointCloud arrays.
// Written here rather than with pcl::VoxelGrid: no PCL headers to compile, no int32
// index overflow on large extents, and a deterministic output order.
#include "mot3d/pointcloud/pointcloud.hpp"

#include <cstdint>
#include <vector>

namespace mot3d::pointcloud {

namespace {

// floor() for a voxel index: std::floor is a libm call without SSE4.1, which cost more than
// the table itself. Only called with |v| < 2^20 (in_key_range), where the cast is exact.
std::int64_t floor_index(float v) {
  const auto i = static_cast<std::int64_t>(v);
  return i - (v < static_cast<float>(i) ? 1 : 0);
}

// 21 bits per axis: voxels up to 2^20 apart on each side of 0 get distinct keys (10 km at a
// 1 cm leaf), which covers any LiDAR frame. A point beyond that, or with a NaN, has no key
// (it would alias another voxel, and the cast would be undefined for huge values).
constexpr float kKeyRange = 1048576.0f;  // 2^20 leaves
bool in_key_range(float v) { return v > -kKeyRange && v < kKeyRange; }

std::uint64_t voxel_key(float sx, float sy, float sz) {  // coordinates in leaves
  constexpr std::uint64_t mask = (1u << 21) - 1;
  const std::int64_t ix = floor_index(sx), iy = floor_index(sy), iz = floor_index(sz);
  return ((static_cast<std::uint64_t>(ix) & mask) << 42) | ((static_cast<std::uint64_t>(iy) & mask) << 21) |
         (static_cast<std::uint64_t>(iz) & mask);
}

// splitmix64's finaliser: neighbouring voxels' keys differ in few bits, this spreads them
// over the table so that linear probing stays short.
std::uint64_t mix(std::uint64_t k) {
  k = (k ^ (k >> 30)) * 0xBF58476D1CE4E5B9ull;
  k = (k ^ (k >> 27)) * 0x94D049BB133111EBull;
  return k ^ (k >> 31);
}

}  // namespace

PointCloud voxel_downsample(const PointCloud& cloud, float leaf_m) {
  if (!(leaf_m > 0.0f) || cloud.empty()) return cloud;
  const float inv = 1.0f / leaf_m;
  // Open addressing with linear probing in one flat table of at least twice the points:
  // std::unordered_map allocated a node per voxel. The table is kept per thread between
  // calls (a frame after a frame needs the same size): a fresh multi-megabyte table
  // costs a page fault per 4 KiB on first touch, more than the whole downsampling.
  // Keys use 63 bits, so all ones marks an empty slot.
  struct Slot {
    std::uint64_t key;
    std::uint32_t voxel;
  };
  constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  int bits = 4;
  while ((std::size_t{1} << bits) < 2 * cloud.size()) ++bits;
  const std::size_t mask = (std::size_t{1} << bits) - 1;
  thread_local std::vector<Slot> table;
  table.assign(mask + 1, Slot{kEmpty, 0});
  std::vector<double> sx, sy, sz, si;
  std::vector<std::uint32_t> count;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float sx_leaves = cloud.x[i] * inv, sy_leaves = cloud.y[i] * inv, sz_leaves = cloud.z[i] * inv;
    if (!in_key_range(sx_leaves) || !in_key_range(sy_leaves) || !in_key_range(sz_leaves)) continue;
    const std::uint64_t key = voxel_key(sx_leaves, sy_leaves, sz_leaves);
    std::size_t h = static_cast<std::size_t>(mix(key) & mask);
    while (table[h].key != kEmpty && table[h].key != key) h = (h + 1) & mask;
    if (table[h].key == kEmpty) {
      table[h] = Slot{key, static_cast<std::uint32_t>(count.size())};
      sx.push_back(0), sy.push_back(0), sz.push_back(0), si.push_back(0), count.push_back(0);
    }
    const std::uint32_t s = table[h].voxel;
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

HeightSplit crop_split(const PointCloud& cloud, const CropBox& box, float split_z_m) {
  HeightSplit out;
  for (PointCloud* part : {&out.above, &out.below}) {
    part->has_intensity = cloud.has_intensity;
    part->dropped_non_finite = cloud.dropped_non_finite;
  }
  const float r2min = box.min_range_m * box.min_range_m;
  const float r2max = box.max_range_m * box.max_range_m;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float r2 = cloud.x[i] * cloud.x[i] + cloud.y[i] * cloud.y[i];
    if (r2 < r2min || r2 > r2max || cloud.z[i] < box.min_z_m || cloud.z[i] > box.max_z_m) continue;
    (cloud.z[i] >= split_z_m ? out.above : out.below).push_back(cloud.x[i], cloud.y[i], cloud.z[i], cloud.intensity[i]);
  }
  return out;
}

void transform(PointCloud& cloud, const Eigen::Isometry3d& T) {
  if (T.isApprox(Eigen::Isometry3d::Identity(), 0.0)) return;
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f q = R * Eigen::Vector3f(cloud.x[i], cloud.y[i], cloud.z[i]) + t;
    cloud.x[i] = q.x();
    cloud.y[i] = q.y();
    cloud.z[i] = q.z();
  }
}

}  // namespace mot3d::pointcloud
