#include "mot3d/io/cloud_files.hpp"

#include "mot3d/io/errors.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;

namespace mot3d::io {

namespace {

// The name without its (possibly double, .pcd.bin) cloud extension.
std::string stem_of(const std::string& path) {
  std::string name = fs::path(path).filename().string();
  return name.substr(0, name.find('.'));
}

}  // namespace

PointCloudFormat point_cloud_format_from_name(const std::string& path) {
  const std::string p = to_lower(path);
  if (ends_with(p, ".pcd.bin")) return PointCloudFormat::NuScenesBin;
  if (ends_with(p, ".pcd")) return PointCloudFormat::Pcd;
  if (ends_with(p, ".bin")) return PointCloudFormat::KittiBin;
  if (ends_with(p, ".ply")) return PointCloudFormat::Ply;
  return PointCloudFormat::Auto;
}

bool is_point_cloud_file(const std::string& path) { return point_cloud_format_from_name(path) != PointCloudFormat::Auto; }

std::map<std::int64_t, std::string> list_point_cloud_frames(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    if (fs::exists(dir, ec)) throw std::runtime_error(dir + ": expected a folder of point clouds, found a file");
    throw std::runtime_error(dir + ": point cloud folder not found");
  }
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && is_point_cloud_file(e.path().string())) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::runtime_error(dir + ": no point clouds (.pcd .bin .pcd.bin .ply)");
  if (files.size() > static_cast<std::size_t>(limits::kMaxFrame))
    throw std::runtime_error(dir + ": more than " + std::to_string(limits::kMaxFrame) + " point clouds");
  // Numbered names up to the frame cap; longer digit names (timestamps) and anything else
  // are numbered by their sorted order.
  const bool numbered = std::all_of(files.begin(), files.end(), [](const std::string& f) {
    const std::string stem = stem_of(f);
    return all_digits(stem) && stem.size() <= 18 && std::stoll(stem) <= limits::kMaxFrame;
  });
  std::map<std::int64_t, std::string> out;
  for (std::size_t i = 0; i < files.size(); ++i)
    out[numbered ? std::stoll(stem_of(files[i])) : static_cast<std::int64_t>(i)] = files[i];
  return out;
}

}  // namespace mot3d::io
