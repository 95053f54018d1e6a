// Scan-to-keyframe registration. Every scan is cropped and voxelised (io's filters) before
// PCL sees it; the keyframe stays prepared, and set as the registration's target, until the
// next one replaces it.
#include "mot3d/detect/odometry.hpp"

#include "mot3d/angles.hpp"
#include "mot3d/detect/detector.hpp"
#include "mot3d/footprint.hpp"
#include "pcl_cloud.hpp"

#include <pcl/registration/gicp.h>
#include <pcl/registration/ndt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace mot3d::detect {

namespace {

// `in` without the points on any of `objects` (a column: any height), in `scratch`; `in`
// itself when there is nothing to leave out. Before the voxel grid: cells cut by a
// footprint's edge keep the centroid of their outside points (dropping whole centroids let a
// standing ego creep 0.1 m).
const pointcloud::PointCloud& off_objects(const pointcloud::PointCloud& in, const std::vector<FootprintTest>& objects,
                                          pointcloud::PointCloud& scratch) {
  if (objects.empty()) return in;
  scratch = {};
  for (std::size_t i = 0; i < in.size(); ++i) {
    const double px = in.x[i], py = in.y[i];
    if (std::none_of(objects.begin(), objects.end(), [&](const FootprintTest& o) { return o.contains(px, py); }))
      scratch.push_back(in.x[i], in.y[i], in.z[i], in.intensity[i]);
  }
  return scratch;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr prepare(const pointcloud::PointCloud& scan, const std::vector<Box3D>& objects,
                                            const OdometryConfig& cfg) {
  pointcloud::CropBox box;
  box.min_range_m = static_cast<float>(cfg.min_range_m);
  box.max_range_m = static_cast<float>(cfg.max_range_m);
  std::vector<FootprintTest> footprints;
  if (cfg.object_margin_m >= 0)
    for (const Box3D& b : objects) footprints.emplace_back(b, cfg.object_margin_m);
  pointcloud::PointCloud scratch;
  if (cfg.method == OdometryMethod::Ndt)  // its cells average the rings
    return to_pcl(pointcloud::voxel_downsample(off_objects(pointcloud::crop(scan, box), footprints, scratch),
                                               static_cast<float>(cfg.ndt_voxel_leaf_m)));
  // GICP: above the ground height at the fine leaf; the ground below it at the coarse one,
  // whose cells span several scan rings, so that it fixes height, roll and pitch without the
  // rings (which travel with the sensor) holding the registration still.
  // The ground's level measured in this scan; with none, nothing is set apart as ground.
  const std::optional<double> height = measured_sensor_height(scan);
  const float ground_cut_m =
      height ? static_cast<float>(cfg.gicp_ground_margin_m - *height) : -std::numeric_limits<float>::infinity();
  const pointcloud::HeightSplit split = pointcloud::crop_split(scan, box, ground_cut_m);
  pointcloud::PointCloud kept =
      pointcloud::voxel_downsample(off_objects(split.above, footprints, scratch), static_cast<float>(cfg.gicp_voxel_leaf_m));
  if (cfg.gicp_ground_voxel_leaf_m > 0) {
    const pointcloud::PointCloud ground = pointcloud::voxel_downsample(off_objects(split.below, footprints, scratch),
                                                                       static_cast<float>(cfg.gicp_ground_voxel_leaf_m));
    for (std::size_t i = 0; i < ground.size(); ++i) kept.push_back(ground.x[i], ground.y[i], ground.z[i], ground.intensity[i]);
  }
  return to_pcl(kept);
}

constexpr std::size_t kMinPoints = 50;  // fewer: registration is not attempted

// One PCL registration whose target stays set between alignments: NDT builds its cell grid
// (GICP its target covariances) once per keyframe, not once per scan.
class Registration {
 public:
  explicit Registration(const OdometryConfig& cfg) : cfg_(cfg) {
    if (cfg.method == OdometryMethod::Ndt) {
      ndt_.setResolution(static_cast<float>(cfg.ndt_resolution_m));
      ndt_.setStepSize(cfg.ndt_step_m);
      ndt_.setTransformationEpsilon(cfg.epsilon_m);
      ndt_.setMaximumIterations(cfg.max_iterations);
    } else {
      gicp_.setMaxCorrespondenceDistance(cfg.gicp_max_correspondence_m);
      gicp_.setTransformationEpsilon(cfg.epsilon_m * cfg.epsilon_m);
      gicp_.setMaximumIterations(cfg.max_iterations);
    }
  }

  void set_target(const pcl::PointCloud<pcl::PointXYZ>::Ptr& target) {
    target_points_ = target->size();
    if (target_points_ < kMinPoints) return;
    if (cfg_.method == OdometryMethod::Ndt) ndt_.setInputTarget(target);
    else gicp_.setInputTarget(target);
  }

  bool has_target() const { return target_points_ >= kMinPoints; }

  /// target <- source from `guess`; the guess itself when the scans are too small or the
  /// registration does not converge.
  Eigen::Isometry3d align(const pcl::PointCloud<pcl::PointXYZ>::Ptr& source, const Eigen::Isometry3d& guess,
                          bool* converged) {
    if (converged) *converged = false;
    if (!has_target() || source->size() < kMinPoints) return guess;
    pcl::PointCloud<pcl::PointXYZ> aligned;
    const Eigen::Matrix4f g = guess.matrix().cast<float>();
    Eigen::Matrix4f result;
    bool ok = false;
    if (cfg_.method == OdometryMethod::Ndt) {
      ndt_.setInputSource(source);
      ndt_.align(aligned, g);
      ok = ndt_.hasConverged();
      result = ndt_.getFinalTransformation();
    } else {
      gicp_.setInputSource(source);
      gicp_.align(aligned, g);
      ok = gicp_.hasConverged();
      result = gicp_.getFinalTransformation();
    }
    if (!ok || !result.allFinite()) return guess;
    if (converged) *converged = true;
    Eigen::Isometry3d out(result.cast<double>());
    // Re-orthonormalise the float rotation so chained poses stay rigid.
    out.linear() = Eigen::Quaterniond(out.rotation()).normalized().toRotationMatrix();
    return out;
  }

 private:
  OdometryConfig cfg_;
  std::size_t target_points_ = 0;
  pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ> ndt_;
  pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp_;
};

}  // namespace

EgoPose to_ego_pose(const Eigen::Isometry3d& T) {
  EgoPose p;
  p.x = T.translation().x();
  p.y = T.translation().y();
  p.z = T.translation().z();
  const Eigen::Vector3d fwd = T.linear().col(0);
  p.yaw = wrap_angle(std::atan2(fwd.y(), fwd.x()));
  return p;
}

struct LidarOdometry::Impl {
  explicit Impl(const OdometryConfig& cfg) : registration(cfg) {}
  Registration registration;  ///< its target: the keyframe
  Eigen::Isometry3d world_from_keyframe = Eigen::Isometry3d::Identity();
};

LidarOdometry::LidarOdometry(const OdometryConfig& cfg) : cfg_(cfg), impl_(std::make_unique<Impl>(cfg)) { validate(cfg_); }
LidarOdometry::~LidarOdometry() = default;

Eigen::Isometry3d LidarOdometry::add_scan(const pointcloud::PointCloud& scan, const std::vector<Box3D>& objects) {
  auto current = prepare(scan, objects, cfg_);
  if (scans_++ == 0) {
    impl_->registration.set_target(current);
    converged_ = false;
    return pose_;
  }
  const Eigen::Isometry3d predicted = pose_ * (cfg_.constant_velocity_guess ? motion_ : Eigen::Isometry3d::Identity());
  const Eigen::Isometry3d guess = impl_->world_from_keyframe.inverse() * predicted;  // keyframe <- current
  const Eigen::Isometry3d keyframe_from_current = impl_->registration.align(current, guess, &converged_);
  const Eigen::Isometry3d pose = impl_->world_from_keyframe * keyframe_from_current;
  motion_ = pose_.inverse() * pose;
  pose_ = pose;
  // A new keyframe once the sensor has moved or turned enough; until then every scan is
  // registered against the same one, so a standing ego accumulates no drift.
  const double moved_m = keyframe_from_current.translation().norm();
  const double turned_rad = Eigen::AngleAxisd(keyframe_from_current.rotation()).angle();
  // A keyframe too small to register against is replaced by the first usable scan.
  if (current->size() >= kMinPoints && (!impl_->registration.has_target() || moved_m >= cfg_.keyframe_distance_m ||
                                        turned_rad >= cfg_.keyframe_angle_deg * kPi / 180.0)) {
    impl_->registration.set_target(current);
    impl_->world_from_keyframe = pose_;
  }
  return pose_;
}

Eigen::Isometry3d LidarOdometry::register_scans(const pointcloud::PointCloud& target, const pointcloud::PointCloud& source,
                                                const Eigen::Isometry3d& guess, const OdometryConfig& cfg,
                                                bool* converged) {
  validate(cfg);
  Registration r(cfg);
  r.set_target(prepare(target, {}, cfg));
  return r.align(prepare(source, {}, cfg), guess, converged);
}

}  // namespace mot3d::detect
