// pointcloud::PointCloud <-> PCL, for the translation units that call PCL.
#pragma once

#include "mot3d/pointcloud/pointcloud.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace mot3d::detect {

inline pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const pointcloud::PointCloud& c) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr out(new pcl::PointCloud<pcl::PointXYZ>);
  out->resize(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) (*out)[i] = pcl::PointXYZ(c.x[i], c.y[i], c.z[i]);
  out->width = static_cast<std::uint32_t>(c.size());
  out->height = 1;
  out->is_dense = true;
  return out;
}

}  // namespace mot3d::detect
