// Writes a simulated sequence in the KITTI-style dataset layout (docs/sim.md):
//   OUT/label_02/SSSS.txt, OUT/detection/sim_{Car,Pedestrian,Cyclist}/SSSS.txt,
//   OUT/calib/SSSS.txt, OUT/velodyne/SSSS/NNNNNN.bin, OUT/poses/SSSS.txt, OUT/manifest.json
// Every file is written atomically (temporary file, then rename).
#pragma once

#include "mot3d/sim/scenario.hpp"
#include "mot3d/sim/simulator.hpp"

#include <array>
#include <cstdint>
#include <string>

namespace mot3d::sim {

struct SimulateOptions {
  std::string output_dir;
  std::uint64_t seed = 1;
  std::string sequence = "0000";     ///< four digits
  bool write_clouds = true;
  std::string scenario_source;       ///< file name recorded in the manifest
};

struct SimulationSummary {
  int frames = 0;
  std::size_t points = 0;
  std::size_t labels = 0;
  std::array<std::size_t, kNumCategories> detections{};  ///< indexed by Category
  std::size_t false_positives = 0;
  double seconds = 0;  ///< wall time
};

/// Writes the dataset through the io writers (labels, detections, calib, poses, clouds),
/// the manifest last.
SimulationSummary write_simulation(const Scenario& scenario, const SimulateOptions& options);

}  // namespace mot3d::sim
