// Paths of the wrong kind given to the visual commands: `render --points` and a figure spec's
// dataset, as a label file, an empty folder, nothing, one cloud file for several frames or
// clouds outside the frames drawn, are refused before anything is drawn (exit 1, the message
// says what was found), instead of pictures without points and exit 0.
#include "run_binary.hpp"
#include "tiny_dataset.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using mot3d::test::run_mot3d_headless;

TEST(WrongKindPaths, RenderPointsMustBeClouds) {
  const std::string d = mot3d::test::write_tiny_dataset("kind_render");
  fs::create_directories(d + "/empty");
  const std::string base = "render --tracks " + d + "/states --size 64x64 --quiet --output " + d + "/out --points ";
  struct Case {
    std::string points, found;
  };
  for (const Case& c : {Case{d + "/label_02/0000.txt", "found a file that is not one by its name: '" + d + "/label_02/0000.txt'"},
                        Case{d + "/empty", "found a folder with none of them: '" + d + "/empty'"},
                        Case{d + "/label_02", "found a folder with none of them: '" + d + "/label_02'"},
                        Case{d + "/label_02", "found a folder with none of them: '" + d + "/label_02'"}}) {
    SCOPED_TRACE(c.points);
    const auto r = run_mot3d_headless(base + c.points, d + "/log");
    EXPECT_EQ(r.rc, 1) << r.log;
    EXPECT_NE(r.log.find("mot3d: error: --points: expected point clouds (.pcd .bin .pcd.bin .ply), as one file or a "
                         "folder of them, " + c.found),
              std::string::npos)
        << r.log;
    EXPECT_FALSE(fs::exists(d + "/out"));
  }
  const auto none = run_mot3d_headless(base + d + "/none", d + "/log");
  EXPECT_EQ(none.rc, 1) << none.log;
  EXPECT_NE(none.log.find("mot3d: error: --points: '" + d + "/none' not found (expected point clouds"), std::string::npos)
      << none.log;
  // The clouds themselves, as a folder or as the KITTI tree's velodyne/ with SSSS/ inside.
  for (const std::string ok : {d + "/velodyne/0000", d + "/velodyne"}) {
    const auto r = run_mot3d_headless(base + ok, d + "/log");
    EXPECT_EQ(r.rc, 0) << r.log;
    fs::remove_all(d + "/out");
  }
  // One cloud file is the cloud of one frame: for three frames it would leave two empty.
  const std::string one = d + "/velodyne/0000/000001.bin";
  auto r1 = run_mot3d_headless(base + one, d + "/log");
  EXPECT_EQ(r1.rc, 1) << r1.log;
  EXPECT_NE(r1.log.find("mot3d: error: --points: one cloud file (" + one + ") for frames 0 to 2: give a folder of clouds, "
                        "one a frame, or --frames with one frame"),
            std::string::npos)
      << r1.log;
  r1 = run_mot3d_headless(base + one + " --frames 1", d + "/log");
  EXPECT_EQ(r1.rc, 0) << r1.log;
  fs::remove_all(d + "/out");
  // A folder whose clouds all lie outside the frames drawn.
  fs::create_directories(d + "/late");
  fs::copy_file(one, d + "/late/000007.bin");
  r1 = run_mot3d_headless(base + d + "/late --frames 0:2", d + "/log");
  EXPECT_EQ(r1.rc, 1) << r1.log;
  EXPECT_NE(r1.log.find("mot3d: error: --points: no cloud of " + d + "/late is in frames 0 to 2 (its clouds are frames 7 to 7)"),
            std::string::npos)
      << r1.log;
  EXPECT_FALSE(fs::exists(d + "/out"));
  // Another option of the same command: a folder where a style file is expected.
  const auto r = run_mot3d_headless(base + d + "/velodyne --style " + d + "/calib", d + "/log");
  EXPECT_EQ(r.rc, 1) << r.log;
  EXPECT_NE(r.log.find("mot3d: error: --style: expected a file, found a folder: '" + d + "/calib'"), std::string::npos) << r.log;
}

TEST(WrongKindPaths, FigureDatasetPathsAreCheckedAtTheirLine) {
  const std::string d = mot3d::test::write_tiny_dataset("kind_figure");
  fs::create_directories(d + "/empty");
  auto spec = [&](const std::string& points) {
    std::ofstream(d + "/spec.yaml") << "page: {width: 6cm, height: 4cm, dpi: 100, columns: 1}\n"
                                       "datasets:\n"
                                       "  sim: {points: " << points << ", tracks: states, sequence: \"0000\"}\n"
                                       "panels:\n"
                                       "  - {frame: 1, dataset: sim}\n";
    return run_mot3d_headless("figure " + d + "/spec.yaml --output " + d + "/fig", d + "/log");
  };
  for (const std::string bad : {"label_02/0000.txt", "empty", "calib"}) {
    SCOPED_TRACE(bad);
    const auto r = spec(bad);
    EXPECT_EQ(r.rc, 1) << r.log;
    EXPECT_NE(r.log.find(d + "/spec.yaml:3: key 'datasets.sim.points': expected point clouds"), std::string::npos) << r.log;
    EXPECT_NE(r.log.find("'" + d + "/" + bad + "'"), std::string::npos) << r.log;
    EXPECT_FALSE(fs::exists(d + "/fig.png"));
  }
  // A cloud file where the dataset's folder of clouds is expected.
  const auto one = spec("velodyne/0000/000001.bin");
  EXPECT_EQ(one.rc, 1) << one.log;
  EXPECT_NE(one.log.find("--points: one cloud file (" + d + "/velodyne/0000/000001.bin) for frames 0 to 2"), std::string::npos)
      << one.log;
  EXPECT_FALSE(fs::exists(d + "/fig.png"));
  const auto ok = spec("velodyne");
  EXPECT_EQ(ok.rc, 0) << ok.log;
  EXPECT_TRUE(fs::exists(d + "/fig.png"));
}
