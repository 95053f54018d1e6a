// The kind of file system entry a path argument must name (a folder, a file, a point cloud,
// a folder of clouds), checked before anything is read, with a message that says what was
// found instead. Every command's path options and the figure spec's dataset paths use it.
#pragma once

#include <cstddef>
#include <string>

namespace mot3d::io {

/// A folder given as clouds is searched for one cloud file, in it and in its sub-folders, among
/// at most this many entries in all; a folder whose clouds lie further is refused with a
/// message saying so (give the sub-folder that holds them).
constexpr std::size_t kMaxFolderEntriesScanned = 1000;

enum class PathKind {
  Folder,        ///< a folder
  File,          ///< a regular file (a label, detection, calibration, results or style file)
  FileOrFolder,  ///< a file, or a folder that holds the sequence's file (layout rules)
  Clouds,        ///< a point cloud file (.pcd .bin .pcd.bin .ply) or a folder holding some,
                 ///< directly or in sequence sub-folders (velodyne/SSSS/)
};

/// What is at `path`, in words: "a folder", "a regular file", "a point cloud file",
/// "a FIFO", "nothing (no such file or folder)", ...
std::string describe_path(const std::string& path);

/// "" when `path` is of `kind`, else what is wrong, e.g. "expected a folder, found a regular
/// file: 'PATH'", "expected point clouds (...), found a folder with none of them: 'PATH'"
/// (or "... none of them among its first 1000 entries ...") or "'PATH' not found (expected a
/// file)".
std::string path_kind_problem(const std::string& path, PathKind kind);

/// Throws std::invalid_argument "ARGUMENT: <path_kind_problem>" unless `path` is of `kind`.
void require_path_kind(const std::string& path, PathKind kind, const std::string& argument);

}  // namespace mot3d::io
