// Where a KITTI-style dataset keeps its files: the one rule every command uses to find
// detections of a class and the sequences of a folder.
#pragma once

#include "mot3d/io/kitti.hpp"
#include "mot3d/types.hpp"

#include <string>
#include <utility>
#include <vector>

namespace mot3d::io {

/// "<prefix>_<Class>" (det_Car, pointrcnn_Pedestrian): a detection folder of one class.
inline std::string class_folder_name(const std::string& prefix, Category c) { return prefix + "_" + to_string(c); }

/// The folders of a KITTI-style tree under `root`, as `mot3d simulate` writes it and every
/// command reads it: label_02/, calib/, poses/, velodyne/SSSS/, detection/<prefix>_<Class>/.
struct DatasetTree {
  std::string root;
  std::string labels() const { return root + "/label_02"; }
  std::string calib() const { return root + "/calib"; }
  std::string poses() const { return root + "/poses"; }
  std::string detections() const { return root + "/detection"; }
  /// detection/<prefix>_<Class>, the per-class folder class_folder() finds.
  std::string detections(const std::string& prefix, Category c) const {
    return detections() + "/" + class_folder_name(prefix, c);
  }
  /// velodyne/SSSS: one sequence's clouds, NNNNNN.bin.
  std::string velodyne(const std::string& sequence) const { return root + "/velodyne/" + sequence; }
};

/// The folder of class `c` in a KITTI-style folder: DIR/<prefix>_<Class> (e.g. pointrcnn_Car,
/// twc_Pedestrian) when exactly one such sub-folder exists, else DIR itself (SSSS.txt files
/// holding every class). Throws std::invalid_argument when several sub-folders end in `_<Class>`.
std::string class_folder(const std::string& dir, Category c);
/// True when class_folder(dir, c) is a sub-folder (its files hold class c only).
bool has_class_folder(const std::string& dir, Category c);

/// Detections given as a path: a single SSSS.txt file (one sequence, any classes), a
/// folder of SSSS.txt files holding every class, or AB3DMOT's per-class layout
/// DIR/<prefix>_<Class>/SSSS.txt (e.g. pointrcnn_Car). A class without its own folder
/// reads DIR/SSSS.txt. Two folders ending in the same `_<Class>` are an error.
class DetectionSource {
 public:
  DetectionSource(const std::string& path, const std::vector<Category>& classes);

  /// Sequence names found for the requested classes, sorted; for a file, its stem.
  std::vector<std::string> sequences() const;
  /// Detections of the requested classes in `sequence`, stably sorted by frame; throws
  /// std::invalid_argument when no file of that sequence exists for any class.
  std::vector<KittiDetection> read(const std::string& sequence) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  bool single_file_ = false;
  std::vector<Category> classes_;
  std::vector<std::pair<Category, std::string>> folders_;  ///< class -> folder
};

}  // namespace mot3d::io
