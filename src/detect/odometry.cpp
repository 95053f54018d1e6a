// Scan-to-scan registration. Both scans are cropped and voxelised (io's filters) before
// PCL sees them; the previous scan stays prepared as the next target.
#include "mot3d/detect/odometry.hpp"

#include "mot3d/angles.hpp"
#include "pcl_cloud.hpp"

#include <pcl/registration/gicp.h>
#include <pcl/registration/ndt.h>

#include <cmath>

namespace mot3d::detect {

namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr prepare(const io::PointCloud& scan, const OdometryConfig& cfg) {
  io::CropBox box;
  box.min_range_m = static_cast<float>(cfg.min_range_m);
  box.max_range_m = static_cast<float>(cfg.max_range_m);
  return to_pcl(io::voxel_downsample(io::crop(scan, box), static_cast<float>(cfg.voxel_leaf_m)));
}

constexpr std::size_t kMinPoints = 50;  // fewer: registration is not attempted

Eigen::Isometry3d align(const pcl::PointCloud<pcl::PointXYZ>::Ptr& target, const pcl::PointCloud<pcl::PointXYZ>::Ptr& source,
                        const Eigen::Isometry3d& guess, const OdometryConfig& cfg, bool* converged) {
  if (converged) *converged = false;
  if (target->size() < kMinPoints || source->size() < kMinPoints) return guess;
  pcl::PointCloud<pcl::PointXYZ> aligned;
  const Eigen::Matrix4f g = guess.matrix().cast<float>();
  Eigen::Matrix4f result;
  bool ok = false;
  if (cfg.method == OdometryMethod::Ndt) {
    pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ> ndt;
    ndt.setResolution(static_cast<float>(cfg.ndt_resolution_m));
    ndt.setStepSize(cfg.ndt_step_m);
    ndt.setTransformationEpsilon(cfg.epsilon_m);
    ndt.setMaximumIterations(cfg.max_iterations);
    ndt.setInputTarget(target);
    ndt.setInputSource(source);
    ndt.align(aligned, g);
    ok = ndt.hasConverged();
    result = ndt.getFinalTransformation();
  } else {
    pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
    gicp.setMaxCorrespondenceDistance(cfg.gicp_max_correspondence_m);
    gicp.setTransformationEpsilon(cfg.epsilon_m * cfg.epsilon_m);
    gicp.setMaximumIterations(cfg.max_iterations);
    gicp.setInputTarget(target);
    gicp.setInputSource(source);
    gicp.align(aligned, g);
    ok = gicp.hasConverged();
    result = gicp.getFinalTransformation();
  }
  if (!ok || !result.allFinite()) return guess;
  if (converged) *converged = true;
  Eigen::Isometry3d out(result.cast<double>());
  // Re-orthonormalise the float rotation so chained poses stay rigid.
  out.linear() = Eigen::Quaterniond(out.rotation()).normalized().toRotationMatrix();
  return out;
}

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
  pcl::PointCloud<pcl::PointXYZ>::Ptr previous;
};

LidarOdometry::LidarOdometry(const OdometryConfig& cfg) : cfg_(cfg), impl_(std::make_unique<Impl>()) { validate(cfg_); }
LidarOdometry::~LidarOdometry() = default;

Eigen::Isometry3d LidarOdometry::add_scan(const io::PointCloud& scan) {
  auto current = prepare(scan, cfg_);
  if (scans_++ == 0) {
    impl_->previous = current;
    converged_ = false;
    return pose_;
  }
  const Eigen::Isometry3d guess = cfg_.constant_velocity_guess ? motion_ : Eigen::Isometry3d::Identity();
  motion_ = align(impl_->previous, current, guess, cfg_, &converged_);
  pose_ = pose_ * motion_;
  if (current->size() >= kMinPoints) impl_->previous = current;
  return pose_;
}

Eigen::Isometry3d LidarOdometry::register_scans(const io::PointCloud& target, const io::PointCloud& source,
                                                const Eigen::Isometry3d& guess, const OdometryConfig& cfg,
                                                bool* converged) {
  return align(prepare(target, cfg), prepare(source, cfg), guess, cfg, converged);
}

}  // namespace mot3d::detect
