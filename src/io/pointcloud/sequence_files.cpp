#include "mot3d/io/pointcloud_sequence.hpp"

#include "mot3d/io/pointcloud.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;

namespace mot3d::io {

namespace {

std::string stem_of(const std::string& path) {
  std::string name = fs::path(path).filename().string();
  return name.substr(0, name.find('.'));
}

bool all_digits(const std::string& s) {
  return !s.empty() && s.size() <= 18 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

std::map<int, std::string> list_point_cloud_frames(const std::string& dir) {
  if (!fs::is_directory(dir)) throw std::runtime_error(dir + ": point cloud folder not found");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && is_point_cloud_file(e.path().string())) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::runtime_error(dir + ": no point clouds (.pcd .bin .pcd.bin .ply)");
  // Numbers up to 1e9 frames; longer names (timestamps) fall back to the sorted order.
  const bool numbered = std::all_of(files.begin(), files.end(), [](const std::string& f) {
    return all_digits(stem_of(f)) && std::stoll(stem_of(f)) < 1000000000LL;
  });
  std::map<int, std::string> out;
  for (std::size_t i = 0; i < files.size(); ++i)
    out[numbered ? std::stoi(stem_of(files[i])) : static_cast<int>(i)] = files[i];
  return out;
}

}  // namespace mot3d::io
