// nuScenes tracking pipeline: a scripted object, the synthetic cases end to end through
// the evaluator, and the CLI (track -> eval, malformed input).
#include "mot3d/eval/nuscenes.hpp"
#include "mot3d/io/nuscenes_frames.hpp"
#include "mot3d/pipeline/nuscenes_track.hpp"
#include "run_binary.hpp"
#include "nuscenes_tiny_db.hpp"
#include "nuscenes_tokens.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

namespace ns = mot3d::io::nuscenes;

namespace {

using mot3d::test::token;

std::vector<int> all_scenes(const ns::Database& db) {
  std::vector<int> s;
  for (std::size_t i = 0; i < db.scenes.size(); ++i) s.push_back(static_cast<int>(i));
  return s;
}

}  // namespace

TEST(NuScenesTrack, OneCarAtConstantVelocityIsOneTrackWithItsVelocity) {
  ns::Database db;
  ns::Submission dets;
  dets.kind = ns::SubmissionKind::Detection;
  ns::Scene scene;
  scene.name = "scene-x";
  const int n = 12;
  for (int k = 0; k < n; ++k) {
    ns::Sample s;
    s.token = token(1, k);
    s.timestamp_us = 5000000 + 500000LL * k + (k == 6 ? 100000 : 0);  // one uneven interval
    s.scene = 0;
    s.lidar_top = k;
    db.samples.push_back(s);
    db.keyframes.push_back({});
    scene.samples.push_back(k);
    ns::SubmissionBox car;
    const double t = static_cast<double>(s.timestamp_us - 5000000) * 1e-6;
    car.translation = {600 + 8.0 * t, 1200 - 6.0 * t, 0.9};  // 10 m/s, heading atan2(-6, 8)
    car.size = {1.9, 4.6, 1.7};
    car.rotation = ns::quaternion_of_yaw(std::atan2(-6.0, 8.0));
    car.name = "car";
    car.score = 0.8;
    // The detector's velocity, absent (NaN, which the devkit allows) in every third sample.
    car.velocity = k % 3 == 1 ? std::array<double, 2>{std::nan(""), std::nan("")} : std::array<double, 2>{8.0, -6.0};
    ns::SubmissionBox cone = car;  // not a tracking class: ignored
    cone.name = "traffic_cone";
    dets.add_sample(s.token, k == 3 ? std::vector<ns::SubmissionBox>{} : std::vector<ns::SubmissionBox>{car, cone});
  }
  db.scenes.push_back(scene);
  mot3d::pipeline::NuScenesTrackOptions opt;
  const ns::Submission out = mot3d::pipeline::track_nuscenes(db, dets, {0}, opt);
  ASSERT_EQ(out.samples.size(), static_cast<std::size_t>(n));
  std::set<std::string> ids;
  for (int k = 0; k < n; ++k) {
    const auto& boxes = out.boxes[static_cast<std::size_t>(k)];
    ASSERT_EQ(boxes.size(), k == 3 ? 0u : 1u) << "sample " << k;  // unassociated frames are not reported
    for (const auto& b : boxes) {
      ids.insert(b.tracking_id);
      EXPECT_EQ(b.name, "car");
      if (k >= 6) {
        EXPECT_NEAR(b.velocity[0], 8.0, 0.8) << k;
        EXPECT_NEAR(b.velocity[1], -6.0, 0.8) << k;
        EXPECT_NEAR(ns::yaw_of(b.rotation), std::atan2(-6.0, 8.0), 0.05);
      }
    }
  }
  EXPECT_EQ(ids.size(), 1u);
  // A sample missing from the detections is an error.
  ns::Submission partial = dets;
  partial.samples.pop_back();
  partial.boxes.pop_back();
  partial.index.erase(token(1, n - 1));
  EXPECT_THROW(mot3d::pipeline::track_nuscenes(db, partial, {0}, opt), std::invalid_argument);
}

TEST(NuScenesTrack, SyntheticCasesGiveValidSubmissions) {
  MOT3D_REQUIRE_SHARED("reference/nuscenes_synthetic/basic/detections.json");
  for (const char* name : {"basic", "dense", "edge", "perfect"}) {
    const std::string dir = mot3d::test::shared_path(std::string("reference/nuscenes_synthetic/") + name);
    const ns::Database db = ns::load_database(dir, "v1.0-synthetic");
    const ns::Submission dets = ns::read_submission(dir + "/detections.json", ns::SubmissionKind::Detection);
    mot3d::pipeline::NuScenesTrackStats st;
    const ns::Submission out = mot3d::pipeline::track_nuscenes(db, dets, all_scenes(db), {}, &st);
    EXPECT_EQ(out.samples.size(), db.samples.size()) << name;
    std::map<std::string, std::string> class_of;
    for (const auto& boxes : out.boxes)
      for (const auto& b : boxes) {
        auto [it, fresh] = class_of.emplace(b.tracking_id, b.name);
        EXPECT_EQ(it->second, b.name) << b.tracking_id;
        EXPECT_TRUE(std::isfinite(b.score));
        EXPECT_TRUE(std::isfinite(b.velocity[0]) && std::isfinite(b.velocity[1]));
      }
    const auto r = mot3d::eval::nuscenes::evaluate_tracking(db, out, all_scenes(db));
    EXPECT_GT(r.overall.amota, 0.4) << name;  // a regression guard (the target is the next test)
    EXPECT_GT(r.overall.mota, 0.4) << name;
  }
}

TEST(NuScenesTrack, BeatsTheCenterPointBaselineInAmota) {
  // CenterPoint's tracker (greedy centre distance after back-projection by the detector's
  // velocity), scored with the devkit on these cases: AMOTA 0.742 (basic), 0.771 (dense).
  MOT3D_REQUIRE_SHARED("reference/nuscenes_synthetic/dense/detections.json");
  for (const auto& [name, baseline] : std::map<std::string, double>{{"basic", 0.742}, {"dense", 0.771}}) {
    const std::string dir = mot3d::test::shared_path("reference/nuscenes_synthetic/" + name);
    const ns::Database db = ns::load_database(dir, "v1.0-synthetic");
    const ns::Submission dets = ns::read_submission(dir + "/detections.json", ns::SubmissionKind::Detection);
    const ns::Submission with = mot3d::pipeline::track_nuscenes(db, dets, all_scenes(db), {});
    EXPECT_GT(mot3d::eval::nuscenes::evaluate_tracking(db, with, all_scenes(db)).overall.amota, baseline) << name;
    // The detector's velocity is what carries it: without it the same tracker falls below.
    mot3d::pipeline::NuScenesTrackOptions blind;
    for (auto& c : blind.config.classes) c.measurement.velocity = 0;
    const ns::Submission without = mot3d::pipeline::track_nuscenes(db, dets, all_scenes(db), blind);
    EXPECT_LT(mot3d::eval::nuscenes::evaluate_tracking(db, without, all_scenes(db)).overall.amota, baseline) << name;
  }
}

TEST(NuScenesTrack, FootprintGateRaisesAmotaOnCasesItWasNotChosenOn) {
  // The gate's speed was chosen on the simulator's scenes; these cases are independent of that.
  MOT3D_REQUIRE_SHARED("reference/nuscenes_synthetic/dense/detections.json");
  for (const std::string name : {"basic", "dense", "edge"}) {
    const std::string dir = mot3d::test::shared_path("reference/nuscenes_synthetic/" + name);
    const ns::Database db = ns::load_database(dir, "v1.0-synthetic");
    const ns::Submission dets = ns::read_submission(dir + "/detections.json", ns::SubmissionKind::Detection);
    mot3d::pipeline::NuScenesTrackOptions off;
    ASSERT_EQ(off.config.of(mot3d::Category::Car).footprint_gate_speed, 3.0);  // the preset's
    for (auto& c : off.config.classes) c.footprint_gate_speed = 0;
    const double with = mot3d::eval::nuscenes::evaluate_tracking(db, mot3d::pipeline::track_nuscenes(db, dets, all_scenes(db), {}),
                                                                 all_scenes(db)).overall.amota;
    const double without = mot3d::eval::nuscenes::evaluate_tracking(db, mot3d::pipeline::track_nuscenes(db, dets, all_scenes(db), off),
                                                                    all_scenes(db)).overall.amota;
    EXPECT_GT(with, without + 0.02) << name;
  }
}

TEST(NuScenesCli, TrackThenEvalAndMalformedInput) {
  MOT3D_REQUIRE_SHARED("reference/nuscenes_synthetic/basic/detections.json");
  const std::string ref = mot3d::test::shared_path("reference/nuscenes_synthetic/basic");
  const std::string tmp = mot3d::test::temp_dir("nscli");
  ASSERT_EQ(mot3d::test::run_mot3d("track --format nuscenes --dataroot '" + ref + "' --version v1.0-synthetic --detections '" +
                                   ref + "/detections.json' --scenes scene-0003 --output " + tmp + "/t.json --export-states " +
                                   tmp + "/states --quiet"),
            0);
  EXPECT_TRUE(std::filesystem::exists(tmp + "/states/scene-0003.jsonl"));
  // Only scene-0003 was tracked: evaluating every scene must refuse (samples missing).
  EXPECT_NE(mot3d::test::run_mot3d("eval --format nuscenes --dataroot '" + ref + "' --version v1.0-synthetic --results " + tmp +
                                   "/t.json --quiet", tmp + "/err.txt"),
            0);
  EXPECT_NE(mot3d::test::slurp(tmp + "/err.txt").find("has no entry for sample"), std::string::npos);
  ASSERT_EQ(mot3d::test::run_mot3d("eval --format nuscenes --dataroot '" + ref + "' --version v1.0-synthetic --results " + tmp +
                                   "/t.json --scenes scene-0003 --json " + tmp + "/m.json --quiet"),
            0);
  EXPECT_NE(mot3d::test::slurp(tmp + "/m.json").find("\"amota\""), std::string::npos);
  // The devkit's own submission through the CLI: AMOTA as the devkit says.
  ASSERT_EQ(mot3d::test::run_mot3d("eval --format nuscenes --dataroot '" + ref + "' --version v1.0-synthetic --results '" + ref +
                                   "/tracking_pred.json'", tmp + "/out.txt"),
            0);
  EXPECT_NE(mot3d::test::slurp(tmp + "/out.txt").find("overall      0.7340  0.7498  0.8913"), std::string::npos);
  // A malformed submission: one message naming file and line, non-zero exit, no JSON left.
  {
    std::ofstream(tmp + "/bad.json") << "{\"meta\":{},\n\"results\":{\"abc\":[]}}";
  }
  EXPECT_NE(mot3d::test::run_mot3d("eval --format nuscenes --dataroot '" + ref + "' --version v1.0-synthetic --results " + tmp +
                                   "/bad.json --json " + tmp + "/bad_m.json", tmp + "/bad.txt"),
            0);
  EXPECT_NE(mot3d::test::slurp(tmp + "/bad.txt").find(tmp + "/bad.json:2: results key 'abc' is not a sample token"),
            std::string::npos)
      << mot3d::test::slurp(tmp + "/bad.txt");
  EXPECT_FALSE(std::filesystem::exists(tmp + "/bad_m.json"));
}

// A detection submission naming a sample the database does not have is refused by `track`
// as by `eval` and `render` (one check, in the submission reader for a database).
TEST(NuScenesCli, TrackRefusesDetectionsOfSamplesNotInTheDatabase) {
  const std::string root = mot3d::test::write_tiny_nuscenes_db("nsforeign");
  const std::string box = "{\"sample_token\":\"%s\",\"translation\":[12,21.5,0.8],\"size\":[1.9,4.5,1.6],"
                          "\"rotation\":[1,0,0,0],\"velocity\":[0,0],\"detection_name\":\"car\","
                          "\"detection_score\":0.9,\"attribute_name\":\"\"}";
  auto entry = [&](const std::string& t) {
    std::string b = box;
    b.replace(b.find("%s"), 2, t);
    return "\"" + t + "\":[" + b + "]";
  };
  std::string results;
  for (int i = 0; i < 5; ++i) results += entry(mot3d::test::token_text(7, i)) + ",";
  const std::string good = "{\"meta\":{\"use_lidar\":true},\"results\":{" + results.substr(0, results.size() - 1) + "}}";
  const std::string foreign = "{\"meta\":{\"use_lidar\":true},\"results\":{" + results +
                              entry(mot3d::test::token_text(7, 99)) + "}}";
  std::ofstream(root + "/good.json") << good;
  std::ofstream(root + "/foreign.json") << foreign;
  const std::string args = "track --format nuscenes --dataroot '" + root + "' --version v1.0-tiny --quiet --detections '" + root;
  ASSERT_EQ(mot3d::test::run_mot3d(args + "/good.json' --output '" + root + "/good_out.json'", root + "/good.txt"), 0)
      << mot3d::test::slurp(root + "/good.txt");
  EXPECT_EQ(mot3d::test::run_mot3d(args + "/foreign.json' --output '" + root + "/out.json'", root + "/err.txt"), 1);
  EXPECT_NE(mot3d::test::slurp(root + "/err.txt")
                .find("mot3d: error: " + root + "/foreign.json:0: sample " + mot3d::test::token_text(7, 99) + " is not in " +
                      root + "/v1.0-tiny (1 of the 6 samples of the submission are not)"),
            std::string::npos)
      << mot3d::test::slurp(root + "/err.txt");
  EXPECT_FALSE(std::filesystem::exists(root + "/out.json"));
}
