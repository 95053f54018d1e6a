// CLI11 checks of path options: the path must be of the kind the option reads (a folder, a
// file, point clouds); the message says what was found instead (io::path_kind_problem).
// Output paths are not checked: they are created.
#pragma once

#include "mot3d/io/path_kind.hpp"

#include <CLI/CLI.hpp>

namespace mot3d::cli {

inline CLI::Validator path_of(io::PathKind kind) {
  return CLI::Validator([kind](std::string& path) { return io::path_kind_problem(path, kind); }, "");
}

/// For LABEL=PATH values (render --tracks, plot --results): the part after the first '='
/// (or the whole text when that is a path of the kind).
inline CLI::Validator labelled_path_of(io::PathKind kind) {
  return CLI::Validator(
      [kind](std::string& text) {
        const std::string whole = io::path_kind_problem(text, kind);
        const auto eq = text.find('=');
        return whole.empty() || eq == std::string::npos ? whole : io::path_kind_problem(text.substr(eq + 1), kind);
      },
      "");
}

inline const CLI::Validator kFolder = path_of(io::PathKind::Folder);
inline const CLI::Validator kFile = path_of(io::PathKind::File);
inline const CLI::Validator kFileOrFolder = path_of(io::PathKind::FileOrFolder);
inline const CLI::Validator kClouds = path_of(io::PathKind::Clouds);

}  // namespace mot3d::cli
