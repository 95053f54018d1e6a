// A folder of point clouds as a sequence: DIR/*.{pcd,bin,pcd.bin,ply}, or the KITTI layout
// DIR/SSSS/*.bin. Frame numbers come from the file names when they are all digits
// (000012.bin -> 12), else from the sorted order.
#pragma once

#include <map>
#include <string>

namespace mot3d::io {

/// Frame -> file. Throws std::runtime_error naming `dir` when it holds no point cloud.
std::map<int, std::string> list_point_cloud_frames(const std::string& dir);

}  // namespace mot3d::io
