// `mot3d track` end to end through the built binary.
#include "run_binary.hpp"
#include "mot3d/io/kitti.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

namespace fs = std::filesystem;

using mot3d::test::run_mot3d;
using mot3d::test::slurp;

TEST(TrackCli, TracksAStraightCarAndWritesKittiResults) {
  const std::string dir = mot3d::test::temp_dir("trackcli");
  fs::create_directories(dir + "/det/sim_Car");
  std::ofstream f(dir + "/det/sim_Car/0000.txt");
  for (int i = 0; i < 20; ++i)  // a car 2 m right, driving away along its heading at 5 m/s
    f << i << ",2,500,150,600,250,5.0,1.5,1.6,3.9,2.0,1.6," << 20 + 0.5 * i << ",-1.5708,-1.6\n";
  f.close();
  ASSERT_EQ(run_mot3d("track --detections " + dir + "/det --category Car --output " + dir + "/out --export-states " + dir +
                    "/states --quiet",
                dir + "/log"),
            0)
      << slurp(dir + "/log");
  const auto res = mot3d::io::read_kitti_tracking(dir + "/out/0000.txt");
  ASSERT_GE(res.size(), 18u);  // every frame but the first (newborn) is reported
  std::set<int> ids;
  for (const auto& o : res) ids.insert(o.track_id);
  EXPECT_EQ(ids.size(), 1u);
  EXPECT_NEAR(res.back().box.z, 20 + 0.5 * 19, 0.3);
  EXPECT_NEAR(res.back().box.x, 2.0, 0.05);
  EXPECT_TRUE(fs::exists(dir + "/states/0000.jsonl"));
  EXPECT_NE(slurp(dir + "/log").find("1 sequences, 20 frames, 1 tracks"), std::string::npos);
  EXPECT_NE(slurp(dir + "/log").find("preset kitti ->"), std::string::npos) << slurp(dir + "/log");

  // With ego poses and no --preset the ground-frame preset runs; a named preset always wins.
  fs::create_directories(dir + "/poses");
  std::ofstream p(dir + "/poses/0000.txt");
  for (int i = 0; i < 20; ++i) p << i << " " << 0.1 * i << " 0 0 0 0\n";
  p.close();
  ASSERT_EQ(run_mot3d("track --detections " + dir + "/det --category Car --poses " + dir + "/poses --output " + dir +
                          "/out_ground --quiet",
                      dir + "/log_ground"),
            0)
      << slurp(dir + "/log_ground");
  EXPECT_NE(slurp(dir + "/log_ground").find("preset ground ->"), std::string::npos) << slurp(dir + "/log_ground");
  ASSERT_EQ(run_mot3d("track --detections " + dir + "/det --category Car --poses " + dir + "/poses --preset seed --output " +
                          dir + "/out_seed --quiet",
                      dir + "/log_seed"),
            0);
  EXPECT_NE(slurp(dir + "/log_seed").find("preset seed ->"), std::string::npos) << slurp(dir + "/log_seed");
  EXPECT_EQ(mot3d::io::read_kitti_tracking(dir + "/out_ground/0000.txt").size(), res.size());
}

TEST(TrackCli, MalformedInputFailsWithFileLineAndWritesNothing) {
  const std::string dir = mot3d::test::temp_dir("trackbad");
  fs::create_directories(dir + "/det");
  std::ofstream(dir + "/det/0000.txt") << "0,2,500,150,600,250,5.0,1.5,1.6,3.9,1,1.6,20,-1.57,-1.6\n"
                                       << "1,2,500,150,600,250,5.0,1.5,nan,3.9,1,1.6,20,-1.57,-1.6\n";
  EXPECT_EQ(run_mot3d("track --detections " + dir + "/det --output " + dir + "/out --quiet", dir + "/log"), 1);
  EXPECT_NE(slurp(dir + "/log").find("0000.txt:2: field 'w' is not finite"), std::string::npos) << slurp(dir + "/log");
  EXPECT_FALSE(fs::exists(dir + "/out/0000.txt"));
  EXPECT_EQ(run_mot3d("track --detections " + dir + "/missing --output " + dir + "/out --quiet", dir + "/log2"), 1);
  EXPECT_NE(slurp(dir + "/log2").find("not found"), std::string::npos);
}

TEST(TrackCli, KittiTrainSplitAllClasses) {
  MOT3D_REQUIRE_SHARED("data/kitti/detection/pointrcnn_Car");
  const std::string dir = mot3d::test::temp_dir("kittitrain");
  ASSERT_EQ(run_mot3d("track --detections " + mot3d::test::shared_path("data/kitti/detection") + " --calib " +
                    mot3d::test::shared_path("data/kitti/calib") + " --category all --output " + dir + " --quiet",
                dir + ".log"),
            0)
      << slurp(dir + ".log");
  std::size_t lines = 0;
  std::set<std::string> types;
  for (const char* s : {"0000", "0002", "0003", "0004", "0005", "0007", "0009", "0011", "0017", "0020"}) {
    const auto res = mot3d::io::read_kitti_tracking(dir + "/" + s + ".txt");
    lines += res.size();
    for (const auto& o : res) {
      types.insert(o.type);
      ASSERT_GT(o.box.l, 0.0);
      ASSERT_GT(o.box.z, -5.0);  // in front of (or just beside) the camera
      ASSERT_LE(o.image_box.x1, o.image_box.x2);
      ASSERT_TRUE(o.score.has_value());
    }
  }
  EXPECT_GT(lines, 15000u);  // ~20k Car + Pedestrian + Cyclist boxes
  EXPECT_EQ(types, (std::set<std::string>{"Car", "Cyclist", "Pedestrian"}));
}

TEST(TrackCli, EmptySequenceGivesAnEmptyResultFile) {
  const std::string dir = mot3d::test::temp_dir("trackempty");
  fs::create_directories(dir + "/det");
  std::ofstream(dir + "/det/0007.txt").close();
  ASSERT_EQ(run_mot3d("track --detections " + dir + "/det --output " + dir + "/out --quiet", dir + "/log"), 0)
      << slurp(dir + "/log");
  ASSERT_TRUE(fs::exists(dir + "/out/0007.txt"));
  EXPECT_EQ(fs::file_size(dir + "/out/0007.txt"), 0u);
  EXPECT_NE(slurp(dir + "/log").find("1 sequences, 0 frames, 0 tracks"), std::string::npos) << slurp(dir + "/log");
}

TEST(TrackCli, BadConfigAndOverrideAreErrors) {
  const std::string dir = mot3d::test::temp_dir("trackcfg");
  fs::create_directories(dir + "/det");
  std::ofstream(dir + "/det/0000.txt") << "0,2,500,150,600,250,5.0,1.5,1.6,3.9,1,1.6,20,-1.57,-1.6\n";
  std::ofstream(dir + "/bad.yaml") << "classes:\n  Car:\n    beta: fast\n";
  EXPECT_EQ(run_mot3d("track --detections " + dir + "/det --output " + dir + "/out --config " + dir + "/bad.yaml --quiet",
                dir + "/log"),
            1);
  EXPECT_NE(slurp(dir + "/log").find("bad.yaml:3: key 'classes.Car.beta': expected a number, not 'fast'"), std::string::npos) << slurp(dir + "/log");
  EXPECT_EQ(run_mot3d("track --detections " + dir + "/det --output " + dir + "/out --set classes.Car.tau_c=2 --quiet",
                dir + "/log2"),
            1);
  EXPECT_NE(slurp(dir + "/log2").find("--set classes.Car.tau_c=2: key 'classes.Car.tau_c': invalid configuration: "
                                     "Car.tau_c must be in (0, 1)"),
            std::string::npos)
      << slurp(dir + "/log2");
  EXPECT_FALSE(fs::exists(dir + "/out/0000.txt"));
}

TEST(TrackCli, PredictDtFromSetAndConfigFileWinsOverTheFramePeriod) {
  // predict_dt 0 (every preset) is one frame period (0.1 s at the default 10 Hz); a value
  // given with --set or in a file is used as it is.
  const std::string dir = mot3d::test::temp_dir("predictdt");
  fs::create_directories(dir + "/det/sim_Car");
  std::ofstream f(dir + "/det/sim_Car/0000.txt");
  for (int i = 0; i < 10; ++i)  // a car driving away at 5 m/s
    f << i << ",2,500,150,600,250,5.0,1.5,1.6,3.9,2.0,1.6," << 20 + 0.5 * i << ",-1.5708,-1.6\n";
  f.close();
  std::ofstream(dir + "/half.yaml") << "preset: kitti\npredict_dt: 0.5\n";
  std::ofstream(dir + "/frame.yaml") << "preset: kitti\npredict_dt: 0.1\n";
  auto run = [&](const std::string& name, const std::string& args) {
    EXPECT_EQ(run_mot3d("track --detections " + dir + "/det --category Car --output " + dir + "/out_" + name +
                            " --export-states " + dir + "/states_" + name + " --quiet " + args,
                        dir + "/log_" + name),
              0)
        << slurp(dir + "/log_" + name);
    return slurp(dir + "/states_" + name + "/0000.jsonl");
  };
  const std::string one_frame = run("default", "");
  ASSERT_NE(one_frame.find("\"pred_xy\""), std::string::npos);
  // Whole state files compared (pred_xy, pred_cov differ), hence no values printed.
  const std::string set = run("set", "--set predict_dt=0.5");
  EXPECT_TRUE(set != one_frame) << "--set predict_dt=0.5 left the predictions as they were";
  EXPECT_TRUE(run("file", "--config " + dir + "/half.yaml") == set) << "predict_dt: 0.5 in a file differs from --set";
  EXPECT_TRUE(run("frame", "--config " + dir + "/frame.yaml") == one_frame)
      << "predict_dt: 0.1 differs from one frame period at 10 Hz";
  // Only the reported prediction moves: the results are the same.
  EXPECT_EQ(slurp(dir + "/out_set/0000.txt"), slurp(dir + "/out_default/0000.txt"));
  EXPECT_EQ(run_mot3d("track --detections " + dir + "/det --output " + dir + "/out_bad --set predict_dt=-1 --quiet",
                      dir + "/log_bad"),
            1);
  EXPECT_NE(slurp(dir + "/log_bad")
                .find("--set predict_dt=-1: key 'predict_dt': invalid configuration: predict_dt must be in [0, 3600] s"),
            std::string::npos)
      << slurp(dir + "/log_bad");
}

TEST(TrackCli, ConfigReferenceInDocsIsCurrent) {
  // docs/config.md is generated from the field table; this fails when it was not regenerated.
  const std::string dir = mot3d::test::temp_dir("configref");
  ASSERT_EQ(run_mot3d("track --config-reference", dir + "/config.md"), 0) << slurp(dir + "/config.md");
  const std::string docs = std::string(MOT3D_SOURCE_DIR) + "/docs/config.md";
  EXPECT_TRUE(slurp(dir + "/config.md") == slurp(docs))
      << docs << " is stale; regenerate it with\n  " << MOT3D_BINARY << " track --config-reference > " << docs;
}
