// Where the files of one class live in a KITTI-style folder: either the folder itself
// (SSSS.txt holding every class) or a per-class sub-folder `<prefix>_<Class>/SSSS.txt`
// (e.g. pointrcnn_Car/, twc_Pedestrian/). One rule for every command that reads them.
#pragma once

#include "mot3d/types.hpp"

#include <string>

namespace mot3d::io {

/// DIR/<prefix>_<Class> when exactly one such sub-folder exists, else DIR itself.
/// Throws std::invalid_argument when several sub-folders end in `_<Class>`.
std::string class_folder(const std::string& dir, Category c);

}  // namespace mot3d::io
