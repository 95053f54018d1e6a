// nuScenes database and submission I/O: tokens, frames, table loading (chains, LIDAR_TOP
// keyframes, shuffled rows), malformed files, submission round trip.
#include "mot3d/io/errors.hpp"
#include "mot3d/io/nuscenes_db.hpp"
#include "mot3d/io/nuscenes_frames.hpp"
#include "mot3d/ego_pose.hpp"
#include "mot3d/io/nuscenes_submission.hpp"
#include "nuscenes_tiny_db.hpp"
#include "nuscenes_tokens.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <tuple>

namespace ns = mot3d::io::nuscenes;

namespace {

std::string tok(int kind, int i) { return mot3d::test::token_text(kind, i); }

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string tiny_db(const std::string& name) { return mot3d::test::write_tiny_nuscenes_db(name); }

std::string read_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const mot3d::io::ParseError& e) {
    return e.what();
  }
  return "(no ParseError)";
}

}  // namespace

TEST(NuScenesToken, ParsesHexAndEmpty) {
  ns::Token t;
  ASSERT_TRUE(ns::parse_token("00112233445566778899aabbccddeeff", t));
  EXPECT_TRUE(t.set);
  EXPECT_EQ(t.str(), "00112233445566778899aabbccddeeff");
  ASSERT_TRUE(ns::parse_token("00112233445566778899AABBCCDDEEFF", t));
  EXPECT_EQ(t.str(), "00112233445566778899aabbccddeeff");
  ASSERT_TRUE(ns::parse_token("", t));
  EXPECT_FALSE(t.set);
  EXPECT_FALSE(ns::parse_token("0011", t));
  EXPECT_FALSE(ns::parse_token("g0112233445566778899aabbccddeeff", t));
}

TEST(NuScenesFrames, BoxRoundTripThroughTheGroundPlaneFrame) {
  for (double yaw : {0.0, 0.3, -2.9, 3.1, 1.5707963267948966}) {
    const ns::Vec3 t{401.5, -1120.25, 0.9}, wlh{1.9, 4.6, 1.7};
    const ns::Quat q = ns::quaternion_of_yaw(yaw);
    const mot3d::Box3D b = ns::to_box3d(t, wlh, q);
    EXPECT_DOUBLE_EQ(b.x, 401.5);
    EXPECT_DOUBLE_EQ(b.y, -1120.25);
    EXPECT_DOUBLE_EQ(b.l, 4.6);  // size is [w, l, h]
    EXPECT_DOUBLE_EQ(b.w, 1.9);
    EXPECT_NEAR(b.yaw, yaw, 1e-12);
    ns::Vec3 t2, wlh2;
    ns::Quat q2;
    ns::from_box3d(b, t2, wlh2, q2);
    EXPECT_EQ(t2, t);
    EXPECT_EQ(wlh2, wlh);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(q2[static_cast<std::size_t>(i)], q[static_cast<std::size_t>(i)], 1e-12);
  }
  // -q is the same rotation; a nuScenes quaternion of 45 degrees about +z.
  EXPECT_NEAR(ns::yaw_of({-0.9238795325112867, 0, 0, -0.3826834323650898}), M_PI / 4, 1e-12);
  EXPECT_NEAR(ns::yaw_of({0.9238795325112867, 0, 0, 0.3826834323650898}), M_PI / 4, 1e-12);
}

// Global -> ego with a keyframe's ego pose: planar poses agree with to_world (the inverse),
// a pitched ego rotates the heading in 3D; the sensor calibration is a plain rigid transform.
TEST(NuScenesFrames, GlobalBoxesIntoTheEgoFrameAndSensorIntoEgo) {
  ns::LidarKeyframe kf;
  kf.ego_translation = {600.0, 1200.0, 0.5};
  kf.ego_rotation = ns::quaternion_of_yaw(M_PI / 2);
  const mot3d::Box3D g = ns::to_box3d({612.0, 1201.5, 0.8}, {1.9, 4.5, 1.6}, ns::quaternion_of_yaw(M_PI / 4));
  const mot3d::Box3D e = ns::to_ego(g, kf);
  EXPECT_NEAR(e.x, 1.5, 1e-9);  // 1.5 m ahead, 12 m to the right
  EXPECT_NEAR(e.y, -12.0, 1e-9);
  EXPECT_NEAR(e.z, 0.3, 1e-9);
  EXPECT_NEAR(e.yaw, -M_PI / 4, 1e-12);
  EXPECT_DOUBLE_EQ(e.l, 4.5);
  const mot3d::Box3D back = mot3d::to_world(e, ns::ego_pose_of(kf));
  EXPECT_NEAR(back.x, g.x, 1e-9);
  EXPECT_NEAR(back.y, g.y, 1e-9);
  EXPECT_NEAR(back.yaw, g.yaw, 1e-12);
  // Pitched +0.1 rad about +y (nose down): a box 10 m ahead on the global ground is
  // 10 cos 0.1 m ahead and 10 sin 0.1 m above the ego's x axis, in ego coordinates.
  ns::LidarKeyframe pitched;
  pitched.ego_rotation = {std::cos(0.05), 0.0, std::sin(0.05), 0.0};  // +0.1 rad about +y
  const mot3d::Box3D p = ns::to_ego(ns::to_box3d({10.0, 0.0, 0.0}, {1, 1, 1}, ns::quaternion_of_yaw(0)), pitched);
  EXPECT_NEAR(p.x, 10 * std::cos(0.1), 1e-9);
  EXPECT_NEAR(p.z, 10 * std::sin(0.1), 1e-9);
  EXPECT_NEAR(p.yaw, 0.0, 1e-12);
  ns::LidarKeyframe s;
  s.sensor_translation = {0.9, 0.0, 1.8};
  s.sensor_rotation = ns::quaternion_of_yaw(M_PI / 2);
  const Eigen::Vector3d q = ns::ego_from_sensor(s) * Eigen::Vector3d(1, 0, 0);
  EXPECT_NEAR((q - Eigen::Vector3d(0.9, 1.0, 1.8)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((ns::global_from_ego(kf) * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(600, 1201, 0.5)).norm(), 0.0, 1e-9);
}

TEST(NuScenesDb, LoadsChainsKeyframesAndAnnotationsFromShuffledRows) {
  const ns::Database db = ns::load_database(tiny_db("nsdb"), "v1.0-tiny");
  ASSERT_EQ(db.scenes.size(), 2u);
  const ns::Scene& a = db.scenes[0];
  ASSERT_EQ(a.samples.size(), 3u);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(db.samples[static_cast<std::size_t>(a.samples[static_cast<std::size_t>(k)])].token.str(), tok(7, k));
  ASSERT_EQ(db.keyframes.size(), 5u);  // LIDAR_TOP keyframes only
  for (int k = 0; k < 3; ++k) {
    const ns::Sample& s = db.samples[static_cast<std::size_t>(a.samples[static_cast<std::size_t>(k)])];
    const ns::LidarKeyframe& kf = db.lidar_of(s);
    EXPECT_DOUBLE_EQ(kf.ego_translation[0], 10.0 * k) << "the sweep's or the camera's pose was taken";
    EXPECT_DOUBLE_EQ(kf.sensor_translation[2], 1.8);
    EXPECT_NEAR(ns::ego_pose_of(kf).yaw, M_PI / 2, 1e-12);
  }
  const ns::Sample& s1 = db.samples[static_cast<std::size_t>(a.samples[1])];
  ASSERT_EQ(s1.annotations.size(), 2u);  // file order within the sample
  EXPECT_EQ(db.annotations[static_cast<std::size_t>(s1.annotations[0])].token.str(), tok(11, 1));
  EXPECT_EQ(db.annotations[static_cast<std::size_t>(s1.annotations[1])].token.str(), tok(11, 2));
  const ns::Annotation& car = db.annotations[static_cast<std::size_t>(s1.annotations[0])];
  EXPECT_EQ(db.category_of(car)->name, "vehicle.car");
  EXPECT_EQ(car.num_lidar_pts, 12);
  EXPECT_EQ(car.num_radar_pts, 1);
  EXPECT_EQ(car.attributes_count, 1);
  EXPECT_EQ(db.attributes[static_cast<std::size_t>(db.annotation_attributes[car.attributes_begin])].name, "vehicle.moving");
  EXPECT_EQ(db.visibilities[static_cast<std::size_t>(car.visibility)].level, "v80-100");
  ASSERT_GE(car.prev, 0);
  EXPECT_EQ(db.annotations[static_cast<std::size_t>(car.prev)].token.str(), tok(11, 0));
  EXPECT_EQ(db.categories[static_cast<std::size_t>(db.annotations[static_cast<std::size_t>(s1.annotations[1])].category)].index, 3);
  EXPECT_EQ(ns::scenes_by_name(db, {"scene-b"}), std::vector<int>{1});
  EXPECT_THROW(ns::scenes_by_name(db, {"scene-z"}), std::invalid_argument);
}

TEST(NuScenesDb, MalformedTablesNameFileLineAndRecord) {
  const std::string root = tiny_db("nsbad");
  const std::string anns = root + "/v1.0-tiny/sample_annotation.json";
  std::ifstream in(anns);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto p = s.rfind(from);
    EXPECT_NE(p, std::string::npos) << from;
    s.replace(p, from.size(), to);
    write(anns, s);
    return read_error([&] { ns::load_database(root, "v1.0-tiny"); });
  };
  // The third record starts on line 30 ("[" on line 1, 14 lines per record).
  EXPECT_EQ(with("\"num_radar_pts\": 1", "\"num_radar_pts\": -1"),
            anns + ":30: record 2: 'num_radar_pts' = -1 is outside [0, 1073741824]");
  EXPECT_EQ(with("\"size\": [1.9, 4.5, 1.6]", "\"size\": [1.9, 4.5]"),
            anns + ":30: record 2: 'size' must have 3 numbers, has 2");
  EXPECT_EQ(with("\"num_radar_pts\": 1\n", "\"x\": 1\n"), anns + ":30: record 2: missing field 'num_radar_pts'");
  EXPECT_EQ(with("\"instance_token\": \"" + tok(10, 0), "\"instance_token\": \"" + tok(10, 7)),
            anns + ":30: record 2: 'instance_token' " + tok(10, 7) + " is not in instance.json");
  EXPECT_EQ(with("\"rotation\": [0.9238795325112867", "\"rotation\": [0.5"),
            anns + ":30: record 2: 'rotation' is not a unit quaternion (norm 0.629640)");
  EXPECT_NE(with("\n]\n", "\n"), "(no ParseError)");  // truncated file
  EXPECT_EQ(with("\"token\": \"" + tok(11, 0) + "\"", "\"token\": \"xyz\""),
            anns + ":30: record 2: 'token' is not a token (32 hex digits or \"\"): 'xyz'");
  write(anns, good);
  EXPECT_NO_THROW(ns::load_database(root, "v1.0-tiny"));
  EXPECT_THROW(ns::load_database(root, "v1.0-none"), std::runtime_error);
}

// The links of the whole database are checked where it is loaded, so that every command
// gets the check: sample chains both ways, scene ends, counts, annotation chains.
TEST(NuScenesDb, InconsistentLinksAreRefusedNamingTheRecords) {
  const std::string root = tiny_db("nslinks");
  const std::string v = root + "/v1.0-tiny/";
  auto text_of = [](const std::string& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  // Each case edits tables (file, from, to), loads, and gives the error; the tables are
  // then restored.
  using Edit = std::tuple<std::string, std::string, std::string>;
  auto with = [&](const std::vector<Edit>& edits) {
    std::map<std::string, std::string> saved;
    for (const auto& [file, from, to] : edits) {
      if (!saved.count(file)) saved[file] = text_of(v + file);
      std::string t = text_of(v + file);
      const auto at = t.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) t.replace(at, from.size(), to);
      write(v + file, t);
    }
    const std::string e = read_error([&] { ns::load_database(root, "v1.0-tiny"); });
    for (const auto& [file, text] : saved) write(v + file, text);
    return e;
  };
  auto sample = [](int i, int prev, int next) {
    return "\"token\":\"" + tok(7, i) + "\",\"timestamp\":" + std::to_string(1000000 + 500000 * i) + ",\"prev\":\"" +
           (prev < 0 ? "" : tok(7, prev)) + "\",\"next\":\"" + (next < 0 ? "" : tok(7, next)) + "\"";
  };
  // A 'prev' that disagrees with the chain of 'next' links.
  EXPECT_EQ(with({{"sample.json", sample(1, 0, 2), sample(1, 2, 2)}}),
            v + "scene.json:0: scene 'scene-a': sample " + tok(7, 1) + " follows " + tok(7, 0) + " but its 'prev' is " + tok(7, 2));
  // The first sample has a 'prev', the last one a 'next'.
  EXPECT_EQ(with({{"sample.json", sample(0, -1, 1), sample(0, 4, 1)}}),
            v + "scene.json:0: scene 'scene-a': first sample " + tok(7, 0) + " has a 'prev' (" + tok(7, 4) + ")");
  EXPECT_EQ(with({{"sample.json", sample(2, 1, -1), sample(2, 1, 3)}}),
            v + "scene.json:0: scene 'scene-a': last sample " + tok(7, 2) + " has a 'next' (" + tok(7, 3) + ")");
  // A sample of scene-a that its chain (first -> ... -> last) never reaches.
  EXPECT_EQ(with({{"sample.json", sample(1, 0, 2), sample(1, 0, -1)},
                  {"scene.json", "\"nbr_samples\":3", "\"nbr_samples\":2"},
                  {"scene.json", "\"last_sample_token\":\"" + tok(7, 2), "\"last_sample_token\":\"" + tok(7, 1)}}),
            v + "sample.json:0: sample " + tok(7, 2) +
                " of scene 'scene-a' is not on the scene's chain from first_sample_token to last_sample_token");
  // Annotations: a 'next' whose 'prev' does not point back; a wrong count; a wrong end.
  EXPECT_EQ(with({{"sample_annotation.json", "\"prev\": \"" + tok(11, 0) + "\"", "\"prev\": \"\""}}),
            v + "sample_annotation.json:0: sample_annotation " + tok(11, 0) + ": its 'next' " + tok(11, 1) + " has 'prev' \"\"");
  EXPECT_EQ(with({{"instance.json", "\"nbr_annotations\":2", "\"nbr_annotations\":3"}}),
            v + "instance.json:0: instance " + tok(10, 0) + ": nbr_annotations is 3 but 2 annotations name it");
  EXPECT_EQ(with({{"instance.json", "\"last_annotation_token\":\"" + tok(11, 1), "\"last_annotation_token\":\"" + tok(11, 0)}}),
            v + "instance.json:0: instance " + tok(10, 0) + ": last_annotation_token " + tok(11, 0) +
                " is not the last of its chain");
  // A scene's log, and the sample of a sweep (not a keyframe), must exist too.
  EXPECT_EQ(with({{"log.json", tok(6, 0), tok(6, 1)}}),
            v + "scene.json:1: record 0: 'log_token' " + tok(6, 0) + " is not in log.json");
  EXPECT_EQ(with({{"sample_data.json", "\"token\":\"" + tok(8, 1) + "\",\"sample_token\":\"" + tok(7, 3),
                   "\"token\":\"" + tok(8, 1) + "\",\"sample_token\":\"" + tok(7, 9)}}),
            v + "sample_data.json:2: record 1: 'sample_token' " + tok(7, 9) + " is not in sample.json");
  EXPECT_NO_THROW(ns::load_database(root, "v1.0-tiny"));
  std::filesystem::remove(v + "log.json");
  try {
    ns::load_database(root, "v1.0-tiny");
    ADD_FAILURE() << "a database without log.json loaded";
  } catch (const std::exception& e) {
    EXPECT_EQ(std::string(e.what()), v + "log.json: cannot read file");
  }
}

// A value echoed in a message is cut: one bad field of megabytes gives a short message.
TEST(NuScenesDb, LongBadValuesAreCutInMessages) {
  const std::string root = tiny_db("nslong");
  const std::string cats = root + "/v1.0-tiny/category.json";
  write(cats, "[{\"token\":\"" + std::string(1 << 20, 'z') + "\",\"name\":\"vehicle.car\"}]");
  const std::string e = read_error([&] { ns::load_database(root, "v1.0-tiny"); });
  EXPECT_EQ(e, cats + ":1: record 0: 'token' is not a token (32 hex digits or \"\"): '" + std::string(80, 'z') +
                   "...' (1048576 characters)");
}

TEST(NuScenesSubmission, TrackingRoundTripAndWriterChecks) {
  ns::Submission sub;
  sub.meta = {{"use_lidar", true}, {"use_camera", false}};
  ns::Token a, b;
  ns::parse_token(tok(7, 0), a);
  ns::parse_token(tok(7, 1), b);
  ns::SubmissionBox x;
  x.translation = {400.125, 1100.5, 0.75};
  x.size = {1.9, 4.6, 1.7};
  x.rotation = ns::quaternion_of_yaw(0.4);
  x.velocity = {1.5, -0.25};
  x.name = "car";
  x.score = 0.625;
  x.tracking_id = "trk \"7\"";
  sub.add_sample(a, {x});
  sub.add_sample(b, {});
  const std::string dir = mot3d::test::temp_dir("nssub");
  ns::write_tracking_submission(dir + "/t.json", sub);
  const ns::Submission back = ns::read_submission(dir + "/t.json", ns::SubmissionKind::Tracking);
  ASSERT_EQ(back.samples.size(), 2u);
  EXPECT_EQ(back.meta, sub.meta);
  ASSERT_EQ(back.find(a)->size(), 1u);
  EXPECT_TRUE(back.find(b)->empty());
  const ns::SubmissionBox& y = back.find(a)->front();
  EXPECT_EQ(y.translation, x.translation);
  EXPECT_EQ(y.rotation, x.rotation);  // shortest round-trip formatting: exact
  EXPECT_EQ(y.velocity, x.velocity);
  EXPECT_EQ(y.tracking_id, x.tracking_id);
  EXPECT_EQ(y.score, 0.625);
  // A track id that changes class is refused, nothing is written.
  ns::SubmissionBox z = x;
  z.name = "truck";
  sub.boxes[1] = {z};
  EXPECT_THROW(ns::write_tracking_submission(dir + "/u.json", sub), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir + "/u.json"));
}

TEST(NuScenesSubmission, ReaderRejectsWhatTheDevkitRejects) {
  const std::string dir = mot3d::test::temp_dir("nssubbad"), p = dir + "/r.json";
  const std::string key = tok(7, 0);
  auto box = [&](const std::string& name, const std::string& sample, const std::string& score) {
    return "{\"sample_token\":\"" + sample + "\",\"translation\":[1,2,3],\"size\":[1,2,3],\"rotation\":[1,0,0,0],"
           "\"velocity\":[0,0],\"tracking_id\":\"a\",\"tracking_name\":\"" + name + "\",\"tracking_score\":" + score + "}";
  };
  auto err = [&](const std::string& results) {
    write(p, "{\"meta\":{\"use_lidar\":true},\n\"results\":{\"" + key + "\":[\n" + results + "]}}");
    return read_error([&] { ns::read_submission(p, ns::SubmissionKind::Tracking, 2); });
  };
  EXPECT_EQ(err(box("car", key, "0.5")), "(no ParseError)");
  EXPECT_EQ(err(box("barrier", key, "0.5")),
            p + ":3: sample " + key + ": box 0: tracking_name 'barrier' is not a nuScenes tracking class");
  EXPECT_EQ(err(box("car", tok(7, 1), "0.5")), p + ":3: sample " + key + ": box 0: 'sample_token' differs from its key in 'results'");
  EXPECT_EQ(err(box("car", key, "\"high\"")), p + ":3: sample " + key + ": box 0: 'tracking_score' must be a number");
  EXPECT_EQ(err(box("car", key, "1") + ",\n" + box("car", key, "1") + ",\n" + box("car", key, "1")),
            p + ":5: sample " + key + " has more than 2 boxes");
  write(p, "{\"results\":{}}");
  EXPECT_EQ(read_error([&] { ns::read_submission(p, ns::SubmissionKind::Tracking); }), p + ":0: missing 'meta'");
}

TEST(NuScenesDb, LoadsTheSyntheticReferenceDatabases) {
  MOT3D_REQUIRE_SHARED("reference/nuscenes_synthetic/edge");
  // Row counts from each case's expected_metrics.json -> counts (edge shuffles its rows).
  const std::map<std::string, std::array<std::size_t, 4>> expect{
      {"basic", {2, 80, 2279, 80}}, {"edge", {2, 50, 763, 50}}, {"dense", {1, 40, 5665, 40}}, {"perfect", {2, 60, 2014, 60}}};
  for (const auto& [name, n] : expect) {
    const ns::Database db = ns::load_database(mot3d::test::shared_path("reference/nuscenes_synthetic/" + name), "v1.0-synthetic");
    EXPECT_EQ(db.scenes.size(), n[0]) << name;
    EXPECT_EQ(db.samples.size(), n[1]) << name;
    EXPECT_EQ(db.annotations.size(), n[2]) << name;
    EXPECT_EQ(db.keyframes.size(), n[3]) << name;
    for (const ns::Scene& s : db.scenes)
      for (std::size_t k = 1; k < s.samples.size(); ++k)
        EXPECT_LT(db.samples[static_cast<std::size_t>(s.samples[k - 1])].timestamp_us,
                  db.samples[static_cast<std::size_t>(s.samples[k])].timestamp_us);
  }
}
