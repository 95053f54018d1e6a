// Odometry on a synthetic street whose true motion is known.
#include "mot3d/angles.hpp"
#include "mot3d/detect/odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mot3d::detect {
namespace {

// Surfaces of a street in the world frame: road, two building rows with gaps, parked cars
// and poles. sample() draws points on them, seen from `sensor` (world <- sensor), in the
// sensor frame, within 50 m.
struct Street {
  struct Box {
    double x0, x1, y0, y1, z0, z1;
  };
  std::vector<Box> boxes;
  Street() {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    for (double x = -60; x < 80; x += 14 + 6 * u(rng)) {  // building fronts with gaps
      boxes.push_back({x, x + 8 + 4 * u(rng), 9, 18, -1.73, 6});
      boxes.push_back({x + 3, x + 12, -20, -10, -1.73, 8});
    }
    for (double x = -40; x < 60; x += 7 + 5 * u(rng)) {   // parked cars, poles
      boxes.push_back({x, x + 4.2, 5, 6.8, -1.73, -0.3});
      boxes.push_back({x + 2, x + 2.2, -7, -6.8, -1.73, 3});
    }
  }
  pointcloud::PointCloud sample(const Eigen::Isometry3d& sensor, std::uint32_t seed) const {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    pointcloud::PointCloud c;
    const Eigen::Isometry3d inv = sensor.inverse();
    auto add = [&](double x, double y, double z) {
      const Eigen::Vector3d p = inv * Eigen::Vector3d(x, y, z);
      if (p.head<2>().norm() < 50) c.push_back(float(p.x()), float(p.y()), float(p.z()), 0.3f);
    };
    const Eigen::Vector3d o = sensor.translation();
    for (int i = 0; i < 20000; ++i) {  // road
      const double r = 2 + 48 * std::sqrt(u(rng)), a = 2 * kPi * u(rng);
      add(o.x() + r * std::cos(a), o.y() + r * std::sin(a), -1.73);
    }
    for (const Box& b : boxes) {
      const int n = static_cast<int>(20 * ((b.x1 - b.x0) + (b.y1 - b.y0)) * (b.z1 - b.z0));
      for (int i = 0; i < n; ++i) {
        const double z = b.z0 + (b.z1 - b.z0) * u(rng);
        if (u(rng) < 0.5) add(b.x0 + (b.x1 - b.x0) * u(rng), u(rng) < 0.5 ? b.y0 : b.y1, z);
        else add(u(rng) < 0.5 ? b.x0 : b.x1, b.y0 + (b.y1 - b.y0) * u(rng), z);
      }
    }
    return c;
  }
};

Eigen::Isometry3d motion(double x, double y, double yaw_deg) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw_deg * kPi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(x, y, 0);
  return t;
}

void expect_recovered(const Eigen::Isometry3d& got, const Eigen::Isometry3d& truth, const char* what, double max_cm) {
  const Eigen::Isometry3d err = truth.inverse() * got;
  const double t_cm = err.translation().norm() * 100;
  const double r_deg = Eigen::AngleAxisd(err.rotation()).angle() * 180 / kPi;
  std::cout << "[ " << what << " ] translation error " << t_cm << " cm, rotation error " << r_deg << " deg\n";
  EXPECT_LT(t_cm, max_cm) << what;
  EXPECT_LT(r_deg, 0.2) << what;
}

TEST(Odometry, RecoversAKnownRigidMotion) {
  const Street street;
  const Eigen::Isometry3d truth = motion(1.0, 0.1, 2.0);  // 10 m/s, turning 20 deg/s at 10 Hz
  const pointcloud::PointCloud a = street.sample(Eigen::Isometry3d::Identity(), 1), b = street.sample(truth, 2);
  for (OdometryMethod m : {OdometryMethod::Ndt, OdometryMethod::Gicp}) {
    OdometryConfig cfg;
    cfg.method = m;
    bool converged = false;
    const Eigen::Isometry3d got = LidarOdometry::register_scans(a, b, Eigen::Isometry3d::Identity(), cfg, &converged);
    EXPECT_TRUE(converged);
    // Measured: NDT (1 m voxels, 3 m cells) 0.36 cm, GICP 0.9 cm; with 2 m cells NDT stopped
    // 6.9 cm off (bench/RESULTS.md).
    expect_recovered(got, truth, m == OdometryMethod::Ndt ? "ndt" : "gicp", 2.0);
  }
}

TEST(Odometry, ChainsScansIntoPoses) {
  const Street street;
  LidarOdometry odo{OdometryConfig{}};
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  EXPECT_TRUE(odo.add_scan(street.sample(truth, 10)).isApprox(Eigen::Isometry3d::Identity()));
  for (int k = 1; k <= 5; ++k) {
    truth = truth * motion(1.0, 0.0, 1.0);
    const Eigen::Isometry3d got = odo.add_scan(street.sample(truth, 10 + k));
    EXPECT_TRUE(odo.last_converged());
    // Scan to scan, NDT lost about 2.5 mm per scan here (3.5 mm after 1, 12 mm after 5; with
    // 2 m cells 6 cm and 16 cm); the bound holds for both methods, keyframes or not.
    EXPECT_LT((got.translation() - truth.translation()).norm(), 0.004 * k + 0.01) << "scan " << k;
  }
  const EgoPose p = to_ego_pose(truth);
  EXPECT_NEAR(p.yaw, 5.0 * kPi / 180, 1e-9);
}

// A standing sensor while a car drives past: scan to scan, every registration adds its small
// error and the moving car pulls each one the same way; against a keyframe the error stays
// that of one registration. Measured with keyframes: GICP (the default) 0.07 cm, NDT 0.12 cm;
// scan to scan: GICP 1.5 cm, NDT 3.4 cm.
TEST(Odometry, AStandingSensorAccumulatesNoDrift) {
  const Street street;
  LidarOdometry odo{OdometryConfig{}};
  Eigen::Isometry3d got = Eigen::Isometry3d::Identity();
  for (int k = 0; k < 25; ++k) {
    pointcloud::PointCloud c = street.sample(Eigen::Isometry3d::Identity(), 100 + static_cast<std::uint32_t>(k));
    const float x0 = -20.0f + 1.0f * static_cast<float>(k);  // a 4.4 m car at 10 m/s, 3 m to the left
    for (float s = 0; s <= 4.4f; s += 0.05f)
      for (float z = -1.6f; z <= -0.3f; z += 0.05f) {
        c.push_back(x0 + s, 2.2f, z, 0.5f);
        c.push_back(x0 + s, 4.0f, z, 0.5f);
        if (s <= 1.8f) c.push_back(x0, 2.2f + s, z, 0.5f);
      }
    got = odo.add_scan(c);
  }
  const double t_cm = got.translation().norm() * 100;
  std::cout << "[ standing sensor, 25 scans ] translation error " << t_cm << " cm\n";
  EXPECT_LT(t_cm, 0.5);
  EXPECT_LT(Eigen::AngleAxisd(got.rotation()).angle() * 180 / kPi, 0.2);
}

// 1 m per scan for 12 scans: the keyframe (4 m by default) is replaced on the way.
TEST(Odometry, KeyframesFollowAMovingSensor) {
  const Street street;
  LidarOdometry odo{OdometryConfig{}};
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  odo.add_scan(street.sample(truth, 50));
  for (int k = 1; k <= 12; ++k) {
    truth = truth * motion(1.0, 0.0, 0.5);
    const Eigen::Isometry3d got = odo.add_scan(street.sample(truth, 50 + static_cast<std::uint32_t>(k)));
    EXPECT_TRUE(odo.last_converged()) << "scan " << k;
    EXPECT_LT((got.translation() - truth.translation()).norm(), 0.03) << "scan " << k;
  }
}

TEST(Odometry, TooFewPointsKeepsThePrediction) {
  LidarOdometry odo{OdometryConfig{}};
  pointcloud::PointCloud few;
  few.push_back(5, 0, 0, 0);
  odo.add_scan(few);
  const Eigen::Isometry3d p = odo.add_scan(few);
  EXPECT_FALSE(odo.last_converged());
  EXPECT_TRUE(p.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE(odo.add_scan(pointcloud::PointCloud{}).isApprox(Eigen::Isometry3d::Identity()));

  // The first usable scan becomes the keyframe: registration starts there.
  const Street street;
  odo.add_scan(street.sample(Eigen::Isometry3d::Identity(), 60));
  EXPECT_FALSE(odo.last_converged());
  const Eigen::Isometry3d step = motion(0.5, 0.0, 0.0);
  const Eigen::Isometry3d got = odo.add_scan(street.sample(step, 61));
  EXPECT_TRUE(odo.last_converged());
  EXPECT_LT((got.translation() - step.translation()).norm(), 0.02);
}

}  // namespace
}  // namespace mot3d::detect
