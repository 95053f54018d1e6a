#include "mot3d/io/dataset_layout.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace fs = std::filesystem;

namespace mot3d::io {

namespace {

bool ends_with_class(const std::string& name, Category c) {
  const std::string suffix = std::string("_") + to_string(c);
  return name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string class_folder(const std::string& dir, Category c) {
  std::vector<std::string> hits;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory() && ends_with_class(e.path().filename().string(), c)) hits.push_back(e.path().string());
  std::sort(hits.begin(), hits.end());
  if (hits.size() > 1)
    throw std::invalid_argument(dir + ": several folders end in _" + std::string(to_string(c)) + " (" + hits[0] +
                                ", " + hits[1] + ")");
  return hits.empty() ? dir : hits.front();
}

bool has_class_folder(const std::string& dir, Category c) { return class_folder(dir, c) != dir; }

DetectionSource::DetectionSource(const std::string& path, const std::vector<Category>& classes)
    : path_(path), classes_(classes) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) {
    single_file_ = true;
    return;
  }
  if (!fs::is_directory(path, ec)) throw std::invalid_argument(path + ": detection file or folder not found");
  for (Category c : classes) folders_.emplace_back(c, class_folder(path, c));
}

std::vector<std::string> DetectionSource::sequences() const {
  if (single_file_) return {fs::path(path_).stem().string()};
  std::set<std::string> all;
  for (const auto& f : folders_)
    for (const auto& s : list_sequences(f.second)) all.insert(s);
  return {all.begin(), all.end()};
}

std::vector<KittiDetection> DetectionSource::read(const std::string& sequence) const {
  auto wanted = [&](const KittiDetection& d) {
    return std::find(classes_.begin(), classes_.end(), d.detection.category) != classes_.end();
  };
  std::vector<KittiDetection> out;
  if (single_file_) {
    for (auto& d : read_kitti_detections(path_))
      if (wanted(d)) out.push_back(std::move(d));
  } else {
    bool any = false;
    std::set<std::string> mixed_read;  // DIR/SSSS.txt is read once for all classes without a folder
    for (const auto& [c, folder] : folders_) {
      const std::string file = folder + "/" + sequence + ".txt";
      std::error_code ec;
      if (!fs::is_regular_file(file, ec)) continue;
      any = true;
      const bool mixed = folder == path_;
      if (mixed && !mixed_read.insert(file).second) continue;
      for (auto& d : read_kitti_detections(file)) {
        const bool own_folder = !mixed && d.detection.category == c;
        const bool from_mixed = mixed && wanted(d) &&
                                std::none_of(folders_.begin(), folders_.end(), [&](const auto& f) {
                                  return f.first == d.detection.category && f.second != path_;
                                });
        if (own_folder || from_mixed) out.push_back(std::move(d));
      }
    }
    if (!any) throw std::invalid_argument("sequence " + sequence + ": no detection file in " + path_);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const KittiDetection& a, const KittiDetection& b) { return a.frame < b.frame; });
  return out;
}

}  // namespace mot3d::io
