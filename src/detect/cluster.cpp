// Clustering on PCL's kd-tree. Euclidean: one neighbour distance everywhere
// (pcl::EuclideanClusterExtraction). Conditional: the distance grows with range like the
// spacing of the beams, so two people walking side by side near the sensor stay apart while
// a car far away stays in one piece.
#include "mot3d/detect/detector.hpp"
#include "pcl_cloud.hpp"

#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>

namespace mot3d::detect {

namespace {

// Range-adaptive region growing on PCL's kd-tree. Two points are neighbours when they are
// closer than tol(r) = min(max_tolerance_m, min_tolerance_m + tolerance_per_m * r), r the
// smaller horizontal range of the two: exactly pcl::ConditionalEuclideanClustering with that
// condition (tested against an all-pairs oracle), but each point searches only its own
// radius tol(r) instead of the largest one for every point. A neighbour farther out has the
// same tol; a nearer one a smaller tol, checked on the distance. Near points, most of a
// frame, search a far smaller ball (bench/RESULTS.md, Detection and odometry).
std::vector<std::vector<int>> conditional_clusters(const io::PointCloud& cloud, const ClusterConfig& cfg) {
  const auto pc = to_pcl(cloud);
  const float t0 = static_cast<float>(cfg.min_tolerance_m), k = static_cast<float>(cfg.tolerance_per_m),
              tmax = static_cast<float>(cfg.max_tolerance_m);
  auto tol = [&](float r) { return std::min(tmax, t0 + k * r); };
  const int n = static_cast<int>(pc->size());
  std::vector<float> range(static_cast<std::size_t>(n));  // metres, horizontal
  for (int i = 0; i < n; ++i) range[static_cast<std::size_t>(i)] = std::hypot((*pc)[i].x, (*pc)[i].y);
  pcl::search::KdTree<pcl::PointXYZ> tree(false);  // unsorted results: the order is not needed
  tree.setInputCloud(pc);
  std::vector<std::vector<int>> out;
  std::vector<char> taken(static_cast<std::size_t>(n), 0);
  std::vector<int> near, cluster;
  std::vector<float> sq_dist;
  for (int seed = 0; seed < n; ++seed) {
    if (taken[static_cast<std::size_t>(seed)]) continue;
    cluster.assign(1, seed);
    taken[static_cast<std::size_t>(seed)] = 1;
    for (std::size_t q = 0; q < cluster.size(); ++q) {
      const int a = cluster[q];
      const float ra = range[static_cast<std::size_t>(a)];
      tree.radiusSearch(a, tol(ra), near, sq_dist);
      for (std::size_t j = 0; j < near.size(); ++j) {
        const auto b = static_cast<std::size_t>(near[j]);
        if (taken[b]) continue;
        const float t = tol(std::min(ra, range[b]));
        if (sq_dist[j] > t * t) continue;
        taken[b] = 1;
        cluster.push_back(near[j]);
      }
    }
    const int size = static_cast<int>(cluster.size());
    if (size >= cfg.min_points && size <= cfg.max_points) out.push_back(cluster);
  }
  return out;
}

}  // namespace

std::vector<std::vector<int>> cluster_points(const io::PointCloud& cloud, const ClusterConfig& cfg) {
  std::vector<std::vector<int>> out;
  if (static_cast<int>(cloud.size()) < cfg.min_points) return out;
  if (cfg.method == ClusterMethod::Conditional) return conditional_clusters(cloud, cfg);
  const auto pc = to_pcl(cloud);
  std::vector<pcl::PointIndices> clusters;
  {
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    tree->setInputCloud(pc);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setClusterTolerance(cfg.tolerance_m);
    ec.setMinClusterSize(cfg.min_points);
    ec.setMaxClusterSize(cfg.max_points);
    ec.setSearchMethod(tree);
    ec.setInputCloud(pc);
    ec.extract(clusters);
  }
  out.reserve(clusters.size());
  for (auto& c : clusters) out.push_back(std::vector<int>(c.indices.begin(), c.indices.end()));
  return out;
}

}  // namespace mot3d::detect
