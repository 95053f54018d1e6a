// Ground as a set of local planes: the road tilts and steps (kerbs, ramps), so one plane
// per sector and range band, each fitted only to points near the plane of the band inside
// it. That keeps car roofs and walls from being taken as ground, and lets the planes
// follow a slope band by band.
#include "ground.hpp"
#include "pcl_cloud.hpp"

#include <pcl/ModelCoefficients.h>
#include <pcl/console/print.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>

namespace mot3d::detect {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Plane n . p + d = 0 with n_z > 0, unit normal.
struct Plane {
  double a = 0, b = 0, c = 1, d = 0;
  double height_at(double x, double y) const { return -(a * x + b * y + d) / c; }
  double signed_distance(double x, double y, double z) const { return a * x + b * y + c * z + d; }
};

}  // namespace

std::vector<std::uint8_t> ground_ransac_bands(const pointcloud::PointCloud& cloud, const GroundConfig& cfg) {
  const std::size_t n = cloud.size();
  std::vector<std::uint8_t> ground(n, 0);
  const int sectors = cfg.sectors;
  const auto& edges = cfg.band_edges_m;
  const int bands = static_cast<int>(edges.size()) - 1;

  // Bucket the points by (sector, band); points beyond the last edge join the last band.
  std::vector<std::vector<int>> cell(static_cast<std::size_t>(sectors * bands));
  for (std::size_t i = 0; i < n; ++i) {
    const double r = std::hypot(cloud.x[i], cloud.y[i]);
    if (r < edges.front()) continue;
    const int b = std::min<int>(bands - 1, static_cast<int>(std::upper_bound(edges.begin(), edges.end(), r) - edges.begin()) - 1);
    double az = std::atan2(cloud.y[i], cloud.x[i]) + kPi;  // [0, 2pi]
    const int s = std::min(sectors - 1, static_cast<int>(az / (2 * kPi) * sectors));
    cell[static_cast<std::size_t>(s * bands + b)].push_back(static_cast<int>(i));
  }

  // A cell without a plane is expected (walls, empty sectors): PCL would print an error.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  const auto pcl_cloud = to_pcl(cloud);
  pcl::SACSegmentation<pcl::PointXYZ> seg;  // deterministic seed (random = false)
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setAxis(Eigen::Vector3f::UnitZ());
  seg.setEpsAngle(static_cast<float>(cfg.max_slope_deg * kPi / 180.0));
  seg.setDistanceThreshold(cfg.distance_threshold_m);
  seg.setMaxIterations(cfg.ransac_iterations);
  seg.setInputCloud(pcl_cloud);

  pcl::PointIndices::Ptr candidates(new pcl::PointIndices);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coeff;
  for (int s = 0; s < sectors; ++s) {
    const double az_mid = (s + 0.5) * 2 * kPi / sectors - kPi;
    Plane inner;  // the road under the sensor
    inner.d = cfg.sensor_height_m;
    for (int b = 0; b < bands; ++b) {
      const auto& idx = cell[static_cast<std::size_t>(s * bands + b)];
      candidates->indices.clear();
      for (int i : idx)
        if (cloud.z[i] - inner.height_at(cloud.x[i], cloud.y[i]) < cfg.seed_margin_m) candidates->indices.push_back(i);
      Plane plane = inner;
      if (static_cast<int>(candidates->indices.size()) >= cfg.min_cell_points) {
        seg.setIndices(candidates);
        seg.segment(inliers, coeff);
        if (coeff.values.size() == 4 && static_cast<int>(inliers.indices.size()) >= cfg.min_cell_points) {
          Plane p{coeff.values[0], coeff.values[1], coeff.values[2], coeff.values[3]};
          if (p.c < 0) p = {-p.a, -p.b, -p.c, -p.d};
          // Accept the plane if it continues the inner one at this band's inner edge.
          const double r = edges[static_cast<std::size_t>(b)] + 0.5 * (edges[static_cast<std::size_t>(b) + 1] - edges[static_cast<std::size_t>(b)]);
          const double x = r * std::cos(az_mid), y = r * std::sin(az_mid);
          if (p.c > 1e-3 && std::abs(p.height_at(x, y) - inner.height_at(x, y)) <= cfg.max_step_m + 0.02 * r) plane = p;
        }
      }
      for (int i : idx)
        if (plane.signed_distance(cloud.x[i], cloud.y[i], cloud.z[i]) <= cfg.distance_threshold_m) ground[static_cast<std::size_t>(i)] = 1;
      inner = plane;
    }
  }
  return ground;
}

}  // namespace mot3d::detect
