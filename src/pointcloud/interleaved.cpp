#include "mot3d/pointcloud/interleaved.hpp"

namespace mot3d::pointcloud {

PointCloud from_xyzi(const std::vector<float>& xyzi) {
  PointCloud c;
  c.reserve(xyzi.size() / 4);
  for (std::size_t i = 0; i + 3 < xyzi.size(); i += 4) c.push_back(xyzi[i], xyzi[i + 1], xyzi[i + 2], xyzi[i + 3]);
  return c;
}

}  // namespace mot3d::pointcloud
