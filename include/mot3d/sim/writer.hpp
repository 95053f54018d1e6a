// Writes a simulated sequence in the dataset layout of docs/interfaces.md:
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

/// One line of an AB3DMOT / PointRCNN detection file (no newline):
/// `frame,type_id,x1,y1,x2,y2,score,h,w,l,x,y,z,rot_y,alpha` in the camera frame.
std::string format_ab3dmot_detection(int frame, const Detection& d);

/// KITTI tracking calib text (P0..P3, R_rect, Tr_velo_cam, Tr_imu_velo).
std::string format_calib(const io::KittiCalib& calib);

SimulationSummary write_simulation(const Scenario& scenario, const SimulateOptions& options);

}  // namespace mot3d::sim
