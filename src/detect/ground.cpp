#include "ground.hpp"

#include "mot3d/detect/detector.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace mot3d::detect {

std::vector<std::uint8_t> classify_ground(const pointcloud::PointCloud& cloud, const GroundConfig& cfg) {
  if (cloud.empty()) return {};
  GroundConfig c = cfg;
  c.sensor_height_m = sensor_height_for(cloud, cfg);
  return c.method == GroundMethod::Morphological ? ground_morphological(cloud, c) : ground_ransac_bands(cloud, c);
}

std::optional<double> measured_sensor_height(const pointcloud::PointCloud& scan) {
  constexpr float kNearestM = 3.0f, kFarthestM = 20.0f, kBinM = 0.1f, kLowestM = -6.0f;
  constexpr int kBins = 60;  // kLowestM .. 0
  constexpr std::size_t kSamples = 8192;
  const std::size_t stride = std::max<std::size_t>(1, scan.size() / kSamples);
  // The sampled points, each as its bin (-1: not sampled there); called per frame, so two
  // passes over the same strided points rather than a copy of them.
  auto bin_of = [&](std::size_t i) {
    const float r2 = scan.x[i] * scan.x[i] + scan.y[i] * scan.y[i];
    const float bin = (scan.z[i] - kLowestM) / kBinM;
    if (r2 < kNearestM * kNearestM || r2 > kFarthestM * kFarthestM || !(bin >= 0 && bin < kBins)) return -1;
    return static_cast<int>(bin);
  };
  std::array<int, kBins> count{};
  bool any = false;
  for (std::size_t i = 0; i < scan.size(); i += stride)
    if (const int b = bin_of(i); b >= 0) ++count[static_cast<std::size_t>(b)], any = true;
  if (!any) return std::nullopt;
  const auto top = std::max_element(count.begin(), count.end()) - count.begin();
  const float centre = kLowestM + (static_cast<float>(top) + 0.5f) * kBinM;
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < scan.size(); i += stride)
    if (bin_of(i) >= 0 && std::abs(scan.z[i] - centre) <= kBinM) sum += scan.z[i], ++n;
  const double level = sum / n;
  if (!(level < 0)) return std::nullopt;
  return -level;
}

double sensor_height_for(const pointcloud::PointCloud& scan, const GroundConfig& cfg) {
  if (cfg.sensor_height_m > 0) return cfg.sensor_height_m;
  return measured_sensor_height(scan).value_or(GroundConfig::kFallbackSensorHeightM);
}

}  // namespace mot3d::detect
