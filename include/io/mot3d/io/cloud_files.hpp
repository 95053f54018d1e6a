// Which files are point clouds and how a folder of them is numbered: the layout rules of
// clouds (reading their contents is the pointcloud library's job). A sequence of clouds is
// DIR/*.{pcd,bin,pcd.bin,ply}, or the KITTI layout DIR/SSSS/*.bin. Frame numbers come from
// the file names when they are all digits up to io::limits::kMaxFrame (000012.bin -> 12),
// else (timestamps, other names) from the sorted order.
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace mot3d::io {

enum class PointCloudFormat {
  Auto,         ///< from the file name: .pcd, .pcd.bin, .bin, .ply
  Pcd,          ///< PCD v0.7: ascii, binary or binary_compressed
  KittiBin,     ///< float32 x y z intensity, no header
  NuScenesBin,  ///< float32 x y z intensity ring (.pcd.bin), no header
  Ply,          ///< ascii or binary PLY with x y z [intensity]
};

/// Format implied by the file name (PointCloudFormat::Auto if none matches).
PointCloudFormat point_cloud_format_from_name(const std::string& path);
/// Whether the name has an extension of a cloud format, e.g. for listing a folder.
bool is_point_cloud_file(const std::string& path);

/// Frame -> file of the clouds in `dir`. Throws std::runtime_error naming `dir` when it is
/// not a folder or holds no point cloud (or more than io::limits::kMaxFrame of them).
std::map<std::int64_t, std::string> list_point_cloud_frames(const std::string& dir);

}  // namespace mot3d::io
