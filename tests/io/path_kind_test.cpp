// Path kinds: a folder given as clouds is searched for one cloud among a bounded number of
// entries, so that `/` or a huge share is answered at once; within the bound the KITTI
// velodyne/SSSS/ layout and flat folders are found.
#include "mot3d/io/path_kind.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using mot3d::io::kMaxFolderEntriesScanned;
using mot3d::io::path_kind_problem;
using mot3d::io::PathKind;

namespace {

std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mot3d_path_kind_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

void touch(const std::string& path) { std::ofstream(path) << "x"; }

}  // namespace

TEST(PathKind, CloudsInTheFolderOrInASequenceSubFolder) {
  const std::string flat = fresh_dir("flat");
  touch(flat + "/000000.bin");
  EXPECT_EQ(path_kind_problem(flat, PathKind::Clouds), "");
  const std::string kitti = fresh_dir("kitti");
  for (int s = 0; s < 21; ++s) fs::create_directories(kitti + "/" + std::to_string(1000 + s));
  touch(kitti + "/1020/000000.pcd");
  EXPECT_EQ(path_kind_problem(kitti, PathKind::Clouds), "");
  const std::string none = fresh_dir("none");
  touch(none + "/0000.txt");
  EXPECT_NE(path_kind_problem(none, PathKind::Clouds).find("found a folder with none of them: '" + none + "'"),
            std::string::npos);
}

TEST(PathKind, AHugeFolderIsAnsweredWithinTheBound) {
  const std::string d = fresh_dir("huge");
  for (std::size_t i = 0; i <= kMaxFolderEntriesScanned; ++i) touch(d + "/" + std::to_string(i) + ".txt");
  const std::string problem = path_kind_problem(d, PathKind::Clouds);
  EXPECT_NE(problem.find("found a folder with none of them among its first " + std::to_string(kMaxFolderEntriesScanned) +
                         " entries"),
            std::string::npos)
      << problem;
  EXPECT_NE(problem.find("'" + d + "'"), std::string::npos) << problem;
  // One entry fewer and the folder is searched to its end: the ordinary answer.
  fs::remove(d + "/0.txt");
  EXPECT_NE(path_kind_problem(d, PathKind::Clouds).find("found a folder with none of them: '" + d + "'"),
            std::string::npos);
  fs::remove_all(d);
}
