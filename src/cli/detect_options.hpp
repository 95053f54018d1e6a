// Detector/odometry parameters from --config and --preset, shared by detect and run.
#pragma once

#include "mot3d/io/detect_yaml.hpp"

#include <string>

namespace mot3d::cli {

inline io::DetectFileConfig detect_file_config(const std::string& config, const std::string& preset) {
  io::DetectFileConfig base{detect::detector_preset(preset), {}};
  return config.empty() ? base : io::load_detect_config(config, base);
}

}  // namespace mot3d::cli
