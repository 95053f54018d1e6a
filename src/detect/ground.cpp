#include "ground.hpp"

#include "mot3d/detect/detector.hpp"

namespace mot3d::detect {

std::vector<std::uint8_t> classify_ground(const pointcloud::PointCloud& cloud, const GroundConfig& cfg) {
  if (cloud.empty()) return {};
  return cfg.method == GroundMethod::Morphological ? ground_morphological(cloud, cfg)
                                                   : ground_ransac_bands(cloud, cfg);
}

}  // namespace mot3d::detect
