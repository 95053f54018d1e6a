// Locating ../shared (real KITTI data and reference results) for data tests.
// Tests that need it call MOT3D_REQUIRE_SHARED(...) and are skipped with a clear
// message when it is absent, as on a fresh clone.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace mot3d::test {

/// $MOT3D_SHARED if set, else the folder configured at build time.
inline std::string shared_dir() {
  if (const char* env = std::getenv("MOT3D_SHARED")) return env;
  return MOT3D_SHARED_DIR;
}
inline std::string shared_path(const std::string& rel) { return shared_dir() + "/" + rel; }
inline bool shared_exists(const std::string& rel) { return std::filesystem::exists(shared_path(rel)); }

/// A fresh, empty temporary folder for one test.
inline std::string temp_dir(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("mot3d_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

}  // namespace mot3d::test

#define MOT3D_REQUIRE_SHARED(rel)                                                        \
  do {                                                                                   \
    if (!::mot3d::test::shared_exists(rel))                                              \
      GTEST_SKIP() << "shared data not found at " << ::mot3d::test::shared_path(rel)     \
                   << " (set MOT3D_SHARED to the folder holding data/ and reference/)"; \
  } while (0)
