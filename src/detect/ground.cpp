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
  std::vector<float> z;
  z.reserve(kSamples + 1);
  std::array<int, kBins> count{};
  const std::size_t stride = std::max<std::size_t>(1, scan.size() / kSamples);
  for (std::size_t i = 0; i < scan.size(); i += stride) {
    const float r2 = scan.x[i] * scan.x[i] + scan.y[i] * scan.y[i];
    const float bin = (scan.z[i] - kLowestM) / kBinM;
    if (r2 < kNearestM * kNearestM || r2 > kFarthestM * kFarthestM || !(bin >= 0 && bin < kBins)) continue;
    z.push_back(scan.z[i]);
    ++count[static_cast<std::size_t>(bin)];
  }
  if (z.empty()) return std::nullopt;
  const auto top = std::max_element(count.begin(), count.end()) - count.begin();
  const float centre = kLowestM + (static_cast<float>(top) + 0.5f) * kBinM;
  double sum = 0;
  int n = 0;
  for (float v : z)
    if (std::abs(v - centre) <= kBinM) sum += v, ++n;
  const double level = sum / n;
  if (!(level < 0)) return std::nullopt;
  return -level;
}

double sensor_height_for(const pointcloud::PointCloud& scan, const GroundConfig& cfg) {
  if (cfg.sensor_height_m > 0) return cfg.sensor_height_m;
  return measured_sensor_height(scan).value_or(GroundConfig::kFallbackSensorHeightM);
}

}  // namespace mot3d::detect
