#include "mot3d/detect/detector.hpp"

#include "mot3d/footprint.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace mot3d::detect {

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

pointcloud::PointCloud preprocess(const pointcloud::PointCloud& cloud, const DetectorConfig& cfg) {
  pointcloud::CropBox box;
  box.min_range_m = static_cast<float>(cfg.crop.min_range_m);
  box.max_range_m = static_cast<float>(cfg.crop.max_range_m);
  box.min_z_m = static_cast<float>(cfg.crop.min_z_m);
  box.max_z_m = static_cast<float>(cfg.crop.max_z_m);
  return pointcloud::voxel_downsample(pointcloud::crop(cloud, box), static_cast<float>(cfg.voxel_leaf_m));
}

namespace {

// Points of `obstacles` not owned by cluster `self` inside box `b`, its footprint shrunk by
// `shrink_m` on every side (the completed size is a prior, real cars differ), at its heights.
int foreign_points_inside(const Box3D& b, double shrink_m, const pointcloud::PointCloud& obstacles,
                          const std::vector<int>& owner, int self) {
  const FootprintTest inside(b, -shrink_m);
  int n = 0;
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (owner[i] != self && std::abs(obstacles.z[i] - b.z) <= 0.5 * b.h && inside.contains(obstacles.x[i], obstacles.y[i])) ++n;
  return n;
}

// ClassifyConfig::car_overlap_min_points: an ambiguous car whose box takes in another object's
// points, and whose other reading takes in none, is turned to that reading.
void take_readings_that_overlap_nothing(DetectStages& st, const std::vector<std::optional<Box3D>>& other_reading,
                                        const ClassifyConfig& cfg) {
  if (cfg.car_overlap_min_points <= 0) return;
  std::vector<int> owner;
  for (std::size_t k = 0; k < st.clusters.size(); ++k) {
    Detection& d = st.per_cluster[k];
    if (!other_reading[k] || d.category != Category::Car) continue;
    if (owner.empty()) {  // built once, for the first ambiguous car
      owner.assign(st.obstacles.size(), -1);
      for (std::size_t j = 0; j < st.clusters.size(); ++j)
        for (int i : st.clusters[j]) owner[static_cast<std::size_t>(i)] = static_cast<int>(j);
    }
    const int self = static_cast<int>(k);
    if (foreign_points_inside(d.box, cfg.car_overlap_shrink_m, st.obstacles, owner, self) < cfg.car_overlap_min_points)
      continue;
    if (foreign_points_inside(*other_reading[k], cfg.car_overlap_shrink_m, st.obstacles, owner, self) == 0)
      d.box = *other_reading[k];
  }
}

}  // namespace

DetectStages detect_stages(const pointcloud::PointCloud& cloud, const DetectorConfig& config) {
  DetectStages st;
  // The ground seed and the wheel rule use the sensor's height: measured on the whole scan
  // unless it is set.
  DetectorConfig cfg = config;
  cfg.ground.sensor_height_m = st.sensor_height_m = sensor_height_for(cloud, config.ground);
  DetectTimings& t = st.timings;
  t.input_points = cloud.size();
  auto t0 = std::chrono::steady_clock::now();
  st.kept = preprocess(cloud, cfg);
  const pointcloud::PointCloud& kept = st.kept;
  t.preprocess_ms = ms_since(t0);
  t.kept_points = kept.size();

  t0 = std::chrono::steady_clock::now();
  st.ground = classify_ground(kept, cfg.ground);
  pointcloud::PointCloud& obstacles = st.obstacles;
  obstacles.reserve(kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i)
    if (!st.ground[i]) obstacles.push_back(kept.x[i], kept.y[i], kept.z[i], kept.intensity[i]);
  t.ground_ms = ms_since(t0);
  t.obstacle_points = obstacles.size();

  t0 = std::chrono::steady_clock::now();
  // Pieces too small to stand alone (a far cyclist's wheel or head) may still join a
  // neighbour in the fragment merge; what is still under min_points after it is dropped.
  ClusterConfig pieces = cfg.cluster;
  if (cfg.cluster.fragment_gap_m > 0) pieces.min_points = std::min(cfg.cluster.min_points, cfg.cluster.min_fragment_points);
  st.clusters = cluster_points(obstacles, pieces);
  merge_fragments(obstacles, st.clusters, cfg);
  st.clusters.erase(std::remove_if(st.clusters.begin(), st.clusters.end(),
                                   [&](const std::vector<int>& c) { return static_cast<int>(c.size()) < cfg.cluster.min_points; }),
                    st.clusters.end());
  t.cluster_ms = ms_since(t0);
  t.clusters = st.clusters.size();

  t0 = std::chrono::steady_clock::now();
  st.per_cluster.resize(st.clusters.size());
  std::vector<std::optional<Box3D>> other_reading(st.clusters.size());
  st.dropped_by.assign(st.clusters.size(), DropRule::None);
  for (std::size_t k = 0; k < st.clusters.size(); ++k) {
    const auto& c = st.clusters[k];
    // Walls, hedges and building fronts, most of a street's points: no box fit needed.
    float x0 = obstacles.x[static_cast<std::size_t>(c[0])], x1 = x0, y0 = obstacles.y[static_cast<std::size_t>(c[0])];
    float y1 = y0, z0 = obstacles.z[static_cast<std::size_t>(c[0])], z1 = z0;
    std::size_t top = static_cast<std::size_t>(c[0]);
    for (int i : c) {
      const auto u = static_cast<std::size_t>(i);
      x0 = std::min(x0, obstacles.x[u]), x1 = std::max(x1, obstacles.x[u]);
      y0 = std::min(y0, obstacles.y[u]), y1 = std::max(y1, obstacles.y[u]);
      z0 = std::min(z0, obstacles.z[u]);
      if (obstacles.z[u] > z1) z1 = obstacles.z[u], top = u;
    }
    const double height = static_cast<double>(z1) - (static_cast<double>(z0) - cfg.ground.distance_threshold_m);  // as fit_box
    if (surely_unknown(x1 - x0, y1 - y0, height, cfg.classify)) {
      st.dropped_by[k] = DropRule::NoClassSize;
      continue;
    }
    if (top_cut(z1, std::hypot(obstacles.x[top], obstacles.y[top]), cfg)) {
      st.dropped_by[k] = DropRule::TopCut;
      continue;
    }
    st.per_cluster[k] = classify_cluster(fit_box(obstacles, c, cfg.ground.distance_threshold_m), cfg.classify, &st.dropped_by[k],
                                         &other_reading[k]);
  }
  take_readings_that_overlap_nothing(st, other_reading, cfg.classify);
  t.boxes_ms = ms_since(t0);
  return st;
}

std::vector<Detection> detect(const pointcloud::PointCloud& cloud, const DetectorConfig& cfg, DetectTimings* timings) {
  DetectStages st = detect_stages(cloud, cfg);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Detection> out;
  for (Detection& d : st.per_cluster)
    if (d.category != Category::Unknown) out.push_back(std::move(d));
  std::stable_sort(out.begin(), out.end(), [](const Detection& a, const Detection& b) { return a.score > b.score; });
  st.timings.boxes_ms += ms_since(t0);
  if (timings) *timings = st.timings;
  return out;
}

}  // namespace mot3d::detect
