#include "mot3d/io/path_kind.hpp"

#include "mot3d/io/cloud_files.hpp"
#include "mot3d/strings.hpp"

#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace mot3d::io {

namespace {

const char* kClouds = "point clouds (.pcd .bin .pcd.bin .ply)";

// A folder with cloud files directly in it, or in one of its sub-folders (velodyne/SSSS/).
// Looks no further than needed: the first cloud found answers. At most
// kMaxFolderEntriesScanned entries are looked at in all, so that a path to a huge tree (`/`, a
// network share) is answered at once instead of after a walk of its whole first level.
enum class CloudSearch { Found, None, GaveUp };

CloudSearch holds_clouds(const fs::path& dir) {
  std::error_code ec;
  std::size_t seen = 0;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (++seen > kMaxFolderEntriesScanned) return CloudSearch::GaveUp;
    if (e.is_regular_file(ec) && is_point_cloud_file(e.path().string())) return CloudSearch::Found;
  }
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_directory(ec)) continue;
    for (const auto& f : fs::directory_iterator(e.path(), ec)) {
      if (++seen > kMaxFolderEntriesScanned) return CloudSearch::GaveUp;
      if (f.is_regular_file(ec) && is_point_cloud_file(f.path().string())) return CloudSearch::Found;
    }
  }
  return CloudSearch::None;
}

std::string expected(PathKind kind) {
  switch (kind) {
    case PathKind::Folder: return "a folder";
    case PathKind::File: return "a file";
    case PathKind::FileOrFolder: return "a file or a folder";
    case PathKind::Clouds: return std::string(kClouds) + ", as one file or a folder of them";
  }
  return "";
}

}  // namespace

std::string describe_path(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  switch (st.type()) {
    case fs::file_type::not_found: return "nothing (no such file or folder)";
    case fs::file_type::directory: return "a folder";
    case fs::file_type::regular: return is_point_cloud_file(path) ? "a point cloud file" : "a regular file";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::socket: return "a socket";
    case fs::file_type::block:
    case fs::file_type::character: return "a device";
    default: return ec ? "nothing readable (" + ec.message() + ")" : "not a file or folder";
  }
}

std::string path_kind_problem(const std::string& path, PathKind kind) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  const bool dir = st.type() == fs::file_type::directory, file = st.type() == fs::file_type::regular;
  const std::string shown = quoted_value(path, 4 * kQuotedValueMax);
  bool ok = false;
  switch (kind) {
    case PathKind::Folder: ok = dir; break;
    case PathKind::File: ok = file; break;
    case PathKind::FileOrFolder: ok = dir || file; break;
    case PathKind::Clouds:
      if (file && !is_point_cloud_file(path))
        return "expected " + expected(kind) + ", found a file that is not one by its name: " + shown;
      if (dir) {
        const CloudSearch found = holds_clouds(path);
        if (found == CloudSearch::None)
          return "expected " + expected(kind) + ", found a folder with none of them: " + shown;
        if (found == CloudSearch::GaveUp)
          return "expected " + expected(kind) + ", found a folder with none of them among its first " +
                 std::to_string(kMaxFolderEntriesScanned) + " entries (its own and its sub-folders'): " + shown;
      }
      ok = dir || file;
      break;
  }
  if (ok) return std::string();
  if (st.type() == fs::file_type::not_found) return shown + " not found (expected " + expected(kind) + ")";
  return "expected " + expected(kind) + ", found " + describe_path(path) + ": " + shown;
}

void require_path_kind(const std::string& path, PathKind kind, const std::string& argument) {
  const std::string problem = path_kind_problem(path, kind);
  if (!problem.empty()) throw std::invalid_argument(argument + ": " + problem);
}

}  // namespace mot3d::io
