#include "ground.hpp"
#include "pcl_cloud.hpp"

#include <pcl/segmentation/progressive_morphological_filter.h>

#include <cmath>

namespace mot3d::detect {

std::vector<std::uint8_t> ground_morphological(const pointcloud::PointCloud& cloud, const GroundConfig& cfg) {
  std::vector<std::uint8_t> ground(cloud.size(), 0);
  pcl::ProgressiveMorphologicalFilter<pcl::PointXYZ> pmf;
  pmf.setInputCloud(to_pcl(cloud));
  pmf.setCellSize(static_cast<float>(cfg.pmf_cell_m));
  pmf.setMaxWindowSize(static_cast<int>(std::lround(cfg.pmf_max_window_m / cfg.pmf_cell_m)));
  pmf.setSlope(static_cast<float>(cfg.pmf_slope));
  pmf.setInitialDistance(static_cast<float>(cfg.pmf_initial_distance_m));
  pmf.setMaxDistance(static_cast<float>(cfg.pmf_max_distance_m));
  std::vector<int> idx;
  pmf.extract(idx);
  for (int i : idx) ground[static_cast<std::size_t>(i)] = 1;
  return ground;
}

}  // namespace mot3d::detect
