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
// Voxel centroids on a face seen at an angle to the voxel grid, and at the corner of two
// faces, can lie farther apart than tol(r) (a 4.2 m car at -40 degrees and 11 m splits at
// its corner: 0.150 m against 0.148 m), while two people 0.15 m apart must stay two. So
// pairs closer than tol + merge_gap_m are kept as weak links, and two clusters joined by
// one are merged only when both are at least merge_min_extent_m long in x or y: no
// pedestrian-sized cluster is ever merged by them.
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
  std::vector<std::pair<int, int>> weak;  ///< (a, b), a < b: within tol + merge gap only
};

using Tree = flann::KDTreeSingleIndex<flann::L2_Simple<float>>;

// tol(r) = min(max_tolerance_m, min_tolerance_m + tolerance_per_m * r), metres.
struct RangeTolerance {
  float t0, per_m, tmax;
  float operator()(float r) const { return std::min(tmax, t0 + per_m * r); }
};

// Keeps the points of one query ball that pass the pair rule, straight into the lists.
class RuleResultSet : public flann::ResultSet<float> {
 public:
  RuleResultSet(const std::vector<float>& range, const RangeTolerance& tol, float gap,
                NeighbourLists& out)
      : range_(range), tol_(tol), gap_(gap), out_(out) {}
  void start(int query) {
    query_ = query;
    range_q_ = range_[static_cast<std::size_t>(query)];
    const float r = tol_(range_q_) + gap_;
    radius_sq_ = r * r;
  }
  bool full() const override { return true; }
  float worstDist() const override { return radius_sq_; }
  void addPoint(float sq_dist, std::size_t index) override {
    const int b = static_cast<int>(index);
    if (!(sq_dist < radius_sq_) || b == query_) return;
    const float t = tol_(std::min(range_q_, range_[index]));
    if (sq_dist <= t * t) out_.items.push_back(b);
    else if (gap_ > 0 && query_ < b && sq_dist <= (t + gap_) * (t + gap_)) out_.weak.emplace_back(query_, b);
  }

 private:
  const std::vector<float>& range_;
  const RangeTolerance tol_;
  float gap_;
  NeighbourLists& out_;
  int query_ = -1;
  float range_q_ = 0, radius_sq_ = 0;
};

NeighbourLists neighbour_lists(const Tree& tree, const std::vector<float>& xyz, const std::vector<float>& range,
                               const ClusterConfig& cfg, int threads) {
  const RangeTolerance tol{static_cast<float>(cfg.min_tolerance_m), static_cast<float>(cfg.tolerance_per_m),
                           static_cast<float>(cfg.max_tolerance_m)};
  const int n = static_cast<int>(range.size());
  const int parts = std::max(1, std::min(threads, n / 2048 + 1));  // small clouds: no thread
  std::vector<NeighbourLists> part(static_cast<std::size_t>(parts));
  auto work = [&](int w) {
    const int lo = static_cast<int>(static_cast<long long>(n) * w / parts);
    const int hi = static_cast<int>(static_cast<long long>(n) * (w + 1) / parts);
    NeighbourLists& out = part[static_cast<std::size_t>(w)];
    out.begin.reserve(static_cast<std::size_t>(hi - lo));
    RuleResultSet result(range, tol, static_cast<float>(cfg.merge_gap_m), out);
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
    all.weak.insert(all.weak.end(), p.weak.begin(), p.weak.end());
  }
  all.begin.push_back(static_cast<int>(all.items.size()));
  return all;
}

std::vector<std::vector<int>> conditional_clusters(const pointcloud::PointCloud& cloud, const ClusterConfig& cfg) {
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
  // Components of the pair rule, in seed order, laid out flat: the points of component p are
  // order[part_begin[p], part_begin[p + 1]) (one allocation per frame, not one per component).
  std::vector<int> order, part_begin, part_of(static_cast<std::size_t>(n), -1);
  order.reserve(static_cast<std::size_t>(n));
  for (int seed = 0; seed < n; ++seed) {
    if (part_of[static_cast<std::size_t>(seed)] >= 0) continue;
    const int id = static_cast<int>(part_begin.size());
    part_begin.push_back(static_cast<int>(order.size()));
    order.push_back(seed);
    part_of[static_cast<std::size_t>(seed)] = id;
    for (std::size_t q = static_cast<std::size_t>(part_begin.back()); q < order.size(); ++q) {
      const auto a = static_cast<std::size_t>(order[q]);
      for (int j = nb.begin[a]; j < nb.begin[a + 1]; ++j) {
        const int b = nb.items[static_cast<std::size_t>(j)];
        if (part_of[static_cast<std::size_t>(b)] >= 0) continue;
        part_of[static_cast<std::size_t>(b)] = id;
        order.push_back(b);
      }
    }
  }
  const std::size_t parts = part_begin.size();
  part_begin.push_back(static_cast<int>(order.size()));
  auto members = [&](std::size_t p) {
    return std::make_pair(order.begin() + part_begin[p], order.begin() + part_begin[p + 1]);
  };
  // Weak links between two long components join them (breadth-first over components).
  std::vector<std::vector<int>> links(parts);
  if (!nb.weak.empty()) {
    std::vector<char> long_part(parts, 0);
    for (std::size_t p = 0; p < parts; ++p) {
      const auto [first, last] = members(p);
      float x0 = cloud.x[static_cast<std::size_t>(*first)], x1 = x0;
      float y0 = cloud.y[static_cast<std::size_t>(*first)], y1 = y0;
      for (auto it = first; it != last; ++it) {
        const auto u = static_cast<std::size_t>(*it);
        x0 = std::min(x0, cloud.x[u]), x1 = std::max(x1, cloud.x[u]);
        y0 = std::min(y0, cloud.y[u]), y1 = std::max(y1, cloud.y[u]);
      }
      long_part[p] = std::max(x1 - x0, y1 - y0) >= cfg.merge_min_extent_m;
    }
    for (const auto& [a, b] : nb.weak) {
      const int pa = part_of[static_cast<std::size_t>(a)], pb = part_of[static_cast<std::size_t>(b)];
      if (pa != pb && long_part[static_cast<std::size_t>(pa)] && long_part[static_cast<std::size_t>(pb)]) {
        links[static_cast<std::size_t>(pa)].push_back(pb);
        links[static_cast<std::size_t>(pb)].push_back(pa);
      }
    }
  }
  std::vector<std::vector<int>> out;
  std::vector<char> done(parts, 0);
  std::vector<int> group;
  for (std::size_t p = 0; p < parts; ++p) {
    if (done[p]) continue;
    done[p] = 1;
    group.assign(1, static_cast<int>(p));
    std::size_t size = static_cast<std::size_t>(part_begin[p + 1] - part_begin[p]);
    for (std::size_t q = 0; q < group.size(); ++q)
      for (int o : links[static_cast<std::size_t>(group[q])])
        if (!done[static_cast<std::size_t>(o)]) {
          done[static_cast<std::size_t>(o)] = 1;
          group.push_back(o);
          size += static_cast<std::size_t>(part_begin[static_cast<std::size_t>(o) + 1] - part_begin[static_cast<std::size_t>(o)]);
        }
    if (size < static_cast<std::size_t>(cfg.min_points) || size > static_cast<std::size_t>(cfg.max_points)) continue;
    std::vector<int> cluster;
    cluster.reserve(size);
    for (int g : group) {
      const auto [first, last] = members(static_cast<std::size_t>(g));
      cluster.insert(cluster.end(), first, last);
    }
    out.push_back(std::move(cluster));
  }
  return out;
}

}  // namespace

std::vector<std::vector<int>> cluster_points(const pointcloud::PointCloud& cloud, const ClusterConfig& cfg) {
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
