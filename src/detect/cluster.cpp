// Clustering on a kd-tree. Euclidean: one neighbour distance everywhere. Conditional:
// the distance grows with range like the spacing of the beams, so two people walking side
// by side near the sensor stay apart while a car far away stays in one piece.
#include "mot3d/detect/detector.hpp"
#include "pcl_cloud.hpp"

#include <pcl/search/kdtree.h>
#include <pcl/segmentation/conditional_euclidean_clustering.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>

namespace mot3d::detect {

std::vector<std::vector<int>> cluster_points(const io::PointCloud& cloud, const ClusterConfig& cfg) {
  std::vector<std::vector<int>> out;
  if (static_cast<int>(cloud.size()) < cfg.min_points) return out;
  const auto pc = to_pcl(cloud);
  std::vector<pcl::PointIndices> clusters;
  if (cfg.method == ClusterMethod::Euclidean) {
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    tree->setInputCloud(pc);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setClusterTolerance(cfg.tolerance_m);
    ec.setMinClusterSize(cfg.min_points);
    ec.setMaxClusterSize(cfg.max_points);
    ec.setSearchMethod(tree);
    ec.setInputCloud(pc);
    ec.extract(clusters);
  } else {
    const float t0 = static_cast<float>(cfg.min_tolerance_m), k = static_cast<float>(cfg.tolerance_per_m),
                tmax = static_cast<float>(cfg.max_tolerance_m);
    pcl::ConditionalEuclideanClustering<pcl::PointXYZ> cec(false);
    cec.setInputCloud(pc);
    cec.setClusterTolerance(tmax);  // the kd-tree radius; the condition below narrows it
    cec.setMinClusterSize(cfg.min_points);
    cec.setMaxClusterSize(cfg.max_points);
    cec.setConditionFunction([t0, k, tmax](const pcl::PointXYZ& a, const pcl::PointXYZ& b, float sq_dist) {
      const float r = std::min(std::hypot(a.x, a.y), std::hypot(b.x, b.y));
      const float tol = std::min(tmax, t0 + k * r);
      return sq_dist <= tol * tol;
    });
    cec.segment(clusters);
  }
  out.reserve(clusters.size());
  for (auto& c : clusters) out.push_back(std::vector<int>(c.indices.begin(), c.indices.end()));
  return out;
}

}  // namespace mot3d::detect
