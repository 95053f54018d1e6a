// Clustering on PCL's kd-tree. Euclidean: one neighbour distance everywhere
// (pcl::EuclideanClusterExtraction). Conditional: the distance grows with range like the
// spacing of the beams, so two people walking side by side near the sensor stay apart while
// a car far away stays in one piece.
#include "mot3d/detect/detector.hpp"
#include "pcl_cloud.hpp"

#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <thread>

namespace mot3d::detect {

namespace {

// Range-adaptive region growing on PCL's kd-tree. Two points are neighbours when they are
// closer than tol(r) = min(max_tolerance_m, min_tolerance_m + tolerance_per_m * r), r the
// smaller horizontal range of the two: exactly pcl::ConditionalEuclideanClustering with that
// condition (tested against an all-pairs oracle), but each point searches only its own
// radius tol(r) instead of the largest one for every point. A neighbour farther out has the
// same tol; a nearer one a smaller tol, checked on the distance. Near points, most of a
// frame, search a far smaller ball (bench/RESULTS.md, Detection and odometry).
//
// The searches, nearly all of the time, only read the tree, so they run first, split over
// `threads` workers, each filling the neighbour lists of its own block of points; the growing
// then walks those lists in seed order, so the clusters and their order do not depend on the
// number of threads. The tree is FLANN's, the one pcl::search::KdTree wraps, queried through
// its result-set interface: the wrapper opens an OpenMP region and allocates result vectors
// on every query, which took a third of a 120k-point frame (bench/RESULTS.md).
struct NeighbourLists {
  std::vector<int> begin;  ///< neighbours of point i: items[begin[i], begin[i + 1])
  std::vector<int> items;
};

using Tree = flann::KDTreeSingleIndex<flann::L2_Simple<float>>;

// Keeps the points of one query ball that pass the pair rule, straight into the lists.
class RuleResultSet : public flann::ResultSet<float> {
 public:
  RuleResultSet(const std::vector<float>& range, const std::function<float(float)>& tol, std::vector<int>& out)
      : range_(range), tol_(tol), out_(out) {}
  void start(int query) {
    query_ = query;
    range_q_ = range_[static_cast<std::size_t>(query)];
    radius_sq_ = tol_(range_q_) * tol_(range_q_);
  }
  bool full() const override { return true; }
  float worstDist() const override { return radius_sq_; }
  void addPoint(float sq_dist, std::size_t index) override {
    if (!(sq_dist < radius_sq_) || static_cast<int>(index) == query_) return;
    const float t = tol_(std::min(range_q_, range_[index]));
    if (sq_dist <= t * t) out_.push_back(static_cast<int>(index));
  }

 private:
  const std::vector<float>& range_;
  const std::function<float(float)>& tol_;
  std::vector<int>& out_;
  int query_ = -1;
  float range_q_ = 0, radius_sq_ = 0;
};

NeighbourLists neighbour_lists(const Tree& tree, const std::vector<float>& xyz, const std::vector<float>& range,
                               const ClusterConfig& cfg, int threads) {
  const float t0 = static_cast<float>(cfg.min_tolerance_m), k = static_cast<float>(cfg.tolerance_per_m),
              tmax = static_cast<float>(cfg.max_tolerance_m);
  const std::function<float(float)> tol = [=](float r) { return std::min(tmax, t0 + k * r); };
  const int n = static_cast<int>(range.size());
  const int parts = std::max(1, std::min(threads, n / 2048 + 1));  // small clouds: no thread
  std::vector<NeighbourLists> part(static_cast<std::size_t>(parts));
  auto work = [&](int w) {
    const int lo = static_cast<int>(static_cast<long long>(n) * w / parts);
    const int hi = static_cast<int>(static_cast<long long>(n) * (w + 1) / parts);
    NeighbourLists& out = part[static_cast<std::size_t>(w)];
    out.begin.reserve(static_cast<std::size_t>(hi - lo));
    RuleResultSet result(range, tol, out.items);
    const flann::SearchParams exact(-1, 0.0f, false);  // unlimited checks, no approximation
    for (int a = lo; a < hi; ++a) {
      out.begin.push_back(static_cast<int>(out.items.size()));
      result.start(a);
      tree.findNeighbors(result, &xyz[3 * static_cast<std::size_t>(a)], exact);
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < parts; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
  NeighbourLists all;
  all.begin.reserve(static_cast<std::size_t>(n) + 1);
  for (const NeighbourLists& p : part) {
    const int offset = static_cast<int>(all.items.size());
    for (int b : p.begin) all.begin.push_back(offset + b);
    all.items.insert(all.items.end(), p.items.begin(), p.items.end());
  }
  all.begin.push_back(static_cast<int>(all.items.size()));
  return all;
}

std::vector<std::vector<int>> conditional_clusters(const io::PointCloud& cloud, const ClusterConfig& cfg) {
  const int n = static_cast<int>(cloud.size());
  std::vector<float> xyz(3 * static_cast<std::size_t>(n)), range(static_cast<std::size_t>(n));  // metres
  for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
    xyz[3 * i] = cloud.x[i], xyz[3 * i + 1] = cloud.y[i], xyz[3 * i + 2] = cloud.z[i];
    range[i] = std::hypot(cloud.x[i], cloud.y[i]);  // horizontal
  }
  Tree tree(flann::Matrix<float>(xyz.data(), static_cast<std::size_t>(n), 3), flann::KDTreeSingleIndexParams(15));
  tree.buildIndex();
  const int hw = static_cast<int>(std::thread::hardware_concurrency());
  const NeighbourLists nb = neighbour_lists(tree, xyz, range, cfg, cfg.threads > 0 ? cfg.threads : std::max(1, hw));
  std::vector<std::vector<int>> out;
  std::vector<char> taken(static_cast<std::size_t>(n), 0);
  std::vector<int> cluster;
  for (int seed = 0; seed < n; ++seed) {
    if (taken[static_cast<std::size_t>(seed)]) continue;
    cluster.assign(1, seed);
    taken[static_cast<std::size_t>(seed)] = 1;
    for (std::size_t q = 0; q < cluster.size(); ++q) {
      const auto a = static_cast<std::size_t>(cluster[q]);
      for (int j = nb.begin[a]; j < nb.begin[a + 1]; ++j) {
        const int b = nb.items[static_cast<std::size_t>(j)];
        if (taken[static_cast<std::size_t>(b)]) continue;
        taken[static_cast<std::size_t>(b)] = 1;
        cluster.push_back(b);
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
