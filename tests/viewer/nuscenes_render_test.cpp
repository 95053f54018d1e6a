// `mot3d render --format nuscenes`: the scene loader's frames (global boxes in each sample's
// ego frame, LIDAR_TOP clouds sensor -> ego), the CLI on a hand-made database with a tiny
// .pcd.bin cloud, bad input (unknown sample token, truncated cloud, missing samples) that
// leaves nothing under the output name, and the synthetic `basic` case of ../shared with
// pixel checks at the boxes' projected positions. Run with DISPLAY unset.
#include "media_util.hpp"
#include "run_binary.hpp"
#include "nuscenes_tiny_db.hpp"
#include "nuscenes_tokens.hpp"
#include "shared_data.hpp"

#include "mot3d/io/nuscenes_db.hpp"
#include "mot3d/io/nuscenes_frames.hpp"
#include "mot3d/io/nuscenes_submission.hpp"
#include "mot3d/scene/colormap.hpp"
#include "mot3d/scene/style.hpp"
#include "mot3d/io/nuscenes_sequence.hpp"
#include "mot3d/scene/sequence.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;
namespace ns = mot3d::io::nuscenes;

namespace mot3d::test {
namespace {

using Result = RunResult;

// `mot3d render --format nuscenes ARGS` with DISPLAY unset, summary line kept.
Result render_nuscenes(const std::string& args) {
  return run_mot3d_headless("render --format nuscenes " + args, temp_dir("ns_render_log") + "/log");
}

// A .pcd.bin cloud: float32 x y z intensity ring per point.
void write_pcd_bin(const std::string& path, const std::vector<std::array<float, 5>>& points) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream f(path, std::ios::binary);
  for (const auto& p : points) f.write(reinterpret_cast<const char*>(p.data()), sizeof p);
}

// The tiny database (nuscenes_tiny_db.hpp) with a tracking submission: one car track
// "trk-1" 0.5 m beside the ground-truth car in scene-a (samples 0, 1), nothing in scene-b
// (empty lists, or no entry at all with `with_scene_b = false`).
std::string write_submission(const std::string& dir, bool with_scene_b = true, const std::string& file = "tracking.json") {
  ns::Submission sub;
  sub.kind = ns::SubmissionKind::Tracking;
  for (int i = 0; i < 5; ++i) {
    if (i >= 3 && !with_scene_b) continue;
    std::vector<ns::SubmissionBox> boxes;
    if (i < 2) {
      ns::SubmissionBox b;
      b.translation = {12.5 + i, 21.5, 0.8};
      b.size = {1.9, 4.5, 1.6};
      b.rotation = ns::quaternion_of_yaw(M_PI / 4);
      b.name = "car";
      b.score = 0.7;
      b.tracking_id = "trk-1";
      boxes.push_back(b);
    }
    sub.add_sample(token(7, i), boxes);
  }
  const std::string path = dir + "/" + file;
  ns::write_tracking_submission(path, sub);
  return path;
}

std::string cloud_path(const ns::Database& db, int sample) {
  return db.dataroot + "/" + db.lidar_of(db.samples[static_cast<std::size_t>(db.sample_index(token(7, sample)))]).filename;
}

TEST(NuScenesRenderSequence, BoxesAndCloudsInEachSamplesEgoFrame) {
  const std::string root = write_tiny_nuscenes_db("ns_seq");
  const std::string results = write_submission(root);
  const ns::Database db = ns::load_database(root, "v1.0-tiny");
  write_pcd_bin(cloud_path(db, 0), {{{1.0f, 0.0f, 0.0f, 7.0f, 3.0f}}});
  write_pcd_bin(cloud_path(db, 1), {{{1.0f, 0.0f, 0.0f, 7.0f, 3.0f}}, {{2.0f, 0.0f, 0.0f, 1.0f, 4.0f}}});
  const ns::Submission sub = ns::read_submission(results, ns::SubmissionKind::Tracking);
  io::NuScenesSceneSources src;
  src.db = &db;
  src.scene = db.scene_index_by_name("scene-a");
  src.results = &sub;
  src.results_path = results;
  const io::Sequence seq = io::open_nuscenes_scene(src);
  ASSERT_EQ(seq.frames.size(), 3u);
  EXPECT_EQ(seq.name, "scene-a");
  EXPECT_NEAR(seq.fps, 2.0, 1e-9);
  EXPECT_EQ(seq.cloud_files.size(), 2u);  // sample 2 has no file: no cloud, no error
  EXPECT_EQ(seq.cloud_files.count(2), 0u);

  // Sample 0: ego at (0, 20) facing +y, the scene frame's origin. The car (12, 21.5) is
  // 1.5 m ahead and 12 m to the right, heading 45 - 90 deg.
  const io::SequenceFrame& f0 = seq.frames[0];
  EXPECT_NEAR(f0.ego.x, 0.0, 1e-9);
  EXPECT_NEAR(f0.ego.yaw, 0.0, 1e-12);
  ASSERT_EQ(f0.ground_truth.size(), 1u);
  EXPECT_EQ(f0.ground_truth[0].type, "car");
  EXPECT_NEAR(f0.ground_truth[0].box.x, 1.5, 1e-9);
  EXPECT_NEAR(f0.ground_truth[0].box.y, -12.0, 1e-9);
  EXPECT_NEAR(f0.ground_truth[0].box.yaw, -M_PI / 4, 1e-9);
  ASSERT_EQ(f0.tracks.size(), 1u);
  EXPECT_NEAR(f0.tracks[0].box.y, -12.5, 1e-9);
  EXPECT_FALSE(f0.tracks_have_confidence);  // a submission alone: coloured by ID
  ASSERT_TRUE(f0.track_names);
  EXPECT_EQ(f0.track_names->at(f0.tracks[0].id), "trk-1 car");
  // Sample 1: ego 10 m further along global +x = 10 m to the right of the first ego; the
  // car (13, 21.5) is (1.5, -3) in that ego's frame, (1.5, -13) in the scene frame. The
  // bicycle rack is not a tracking class.
  const io::SequenceFrame& f1 = seq.frames[1];
  EXPECT_NEAR(f1.ego.x, 0.0, 1e-9);
  EXPECT_NEAR(f1.ego.y, -10.0, 1e-9);
  EXPECT_NEAR(f1.ego.yaw, 0.0, 1e-12);
  ASSERT_EQ(f1.ground_truth.size(), 1u);
  EXPECT_NEAR(f1.ground_truth[0].box.x, 1.5, 1e-9);
  EXPECT_NEAR(f1.ground_truth[0].box.y, -13.0, 1e-9);
  EXPECT_EQ(f1.tracks.at(0).id, f0.tracks[0].id);  // one tracking_id, one track ID
  // Clouds: the sensor sits at (0.9, 0, 1.8) in the ego frame.
  viewer::PointStyle ps;
  const auto c0 = viewer::load_frame_points(seq, f0, ps);
  ASSERT_TRUE(c0);
  ASSERT_EQ(c0->size(), 1u);
  EXPECT_NEAR(c0->x[0], 1.9f, 1e-5f);
  EXPECT_NEAR(c0->y[0], 0.0f, 1e-5f);
  EXPECT_NEAR(c0->z[0], 1.8f, 1e-5f);
  EXPECT_FLOAT_EQ(c0->intensity[0], 7.0f);
  const auto c1 = viewer::load_frame_points(seq, f1, ps);
  ASSERT_TRUE(c1);
  ASSERT_EQ(c1->size(), 2u);
  EXPECT_NEAR(c1->x[1], 2.9f, 1e-5f);
  EXPECT_NEAR(c1->y[1], -10.0f, 1e-5f);
  EXPECT_FALSE(viewer::load_frame_points(seq, seq.frames[2], ps));
  fs::remove_all(root);
}

// A state export (global frame, sequence "<scene>/<class>", frame = sample index): tracks
// with their prediction and covariance in the ego frame, named like the submission's ids;
// an export of another scene or a frame past the scene is an error naming the file.
TEST(NuScenesRenderSequence, StateExportTracksInTheEgoFrame) {
  const std::string root = write_tiny_nuscenes_db("ns_states");
  const std::string results = write_submission(root);
  const ns::Database db = ns::load_database(root, "v1.0-tiny");
  const ns::Submission sub = ns::read_submission(results, ns::SubmissionKind::Tracking);
  io::ExportedFrame e;
  e.sequence = "scene-a/car";
  e.result.frame = 0;
  TrackReport t;
  t.id = 7;
  t.category = Category::Car;
  t.box = ns::to_box3d({12.0, 21.5, 0.8}, {1.9, 4.5, 1.6}, ns::quaternion_of_yaw(M_PI / 4));
  t.confidence = 0.9;
  t.high_confidence = true;
  t.predicted_xy = {12.0, 23.5};                      // 2 m along global +y = ego forward
  t.predicted_cov_xy << 4.0, 0.0, 0.0, 1.0;           // 2 m sigma along global x
  e.result.tracks.push_back(t);
  Detection d;
  d.box = t.box;
  e.detections.push_back(d);
  std::vector<io::ExportedFrame> states{e};
  io::NuScenesSceneSources src;
  src.db = &db;
  src.scene = db.scene_index_by_name("scene-a");
  src.results = &sub;
  src.results_path = results;
  src.states = &states;
  src.states_path = root + "/states/scene-a.jsonl";
  const io::Sequence seq = io::open_nuscenes_scene(src);
  const io::SequenceFrame& f0 = seq.frames.at(0);
  ASSERT_EQ(f0.tracks.size(), 1u);  // the export's tracklets replace the submission's boxes
  const TrackReport& r = f0.tracks[0];
  EXPECT_NEAR(r.box.x, 1.5, 1e-9);
  EXPECT_NEAR(r.box.y, -12.0, 1e-9);
  EXPECT_NEAR(r.predicted_xy.x(), 3.5, 1e-9);
  EXPECT_NEAR(r.predicted_xy.y(), -12.0, 1e-9);
  EXPECT_NEAR(r.predicted_cov_xy(0, 0), 1.0, 1e-9);  // global x is the ego's -y
  EXPECT_NEAR(r.predicted_cov_xy(1, 1), 4.0, 1e-9);
  EXPECT_EQ(f0.track_names->at(r.id), "scene-a_car_7 car");
  EXPECT_TRUE(f0.tracks_have_confidence && f0.tracks_have_prediction);
  ASSERT_EQ(f0.detections.size(), 1u);
  EXPECT_NEAR(f0.detections[0].box.y, -12.0, 1e-9);
  EXPECT_TRUE(seq.frames[1].tracks.empty());
  auto error_of = [&](const io::ExportedFrame& bad) {
    std::vector<io::ExportedFrame> v{bad};
    src.states = &v;
    try {
      io::open_nuscenes_scene(src);
    } catch (const std::exception& x) {
      return std::string(x.what());
    }
    return std::string("(no error)");
  };
  io::ExportedFrame other = e;
  other.sequence = "scene-b/car";
  EXPECT_EQ(error_of(other).rfind(src.states_path + ": sequence 'scene-b/car' is not of scene scene-a", 0), 0u) << error_of(other);
  io::ExportedFrame late = e;
  late.result.frame = 3;
  EXPECT_EQ(error_of(late), src.states_path + ": frame 3 of scene-a/car is beyond the scene's 3 samples");
  io::ExportedFrame cone = e;
  cone.sequence = "scene-a/traffic_cone";
  EXPECT_NE(error_of(cone).find("'traffic_cone' is not a tracking class"), std::string::npos);
  fs::remove_all(root);
}

TEST(NuScenesRenderCli, TinyDatabaseOneFolderPerSceneWithCloudsAndVideos) {
  const std::string root = write_tiny_nuscenes_db("ns_cli");
  const std::string results = write_submission(root);
  const ns::Database db = ns::load_database(root, "v1.0-tiny");
  write_pcd_bin(cloud_path(db, 0), {{{1.0f, 0.0f, 0.0f, 7.0f, 3.0f}}});
  write_pcd_bin(cloud_path(db, 4), {{{3.0f, 1.0f, 0.0f, 7.0f, 3.0f}}});
  const std::string out = root + "/out";
  const auto r = render_nuscenes("--dataroot '" + root + "' --version v1.0-tiny --results '" + results + "' --output '" + out +
                                 "' --size 320x180 --view bev --video '" + out + "/v.mp4'");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_NE(r.log.find("2 scenes, 5 frames (2 with a LIDAR_TOP cloud)"), std::string::npos) << r.log;
  EXPECT_EQ(count_files(out + "/scene-a/frames", ".png"), 3);
  EXPECT_EQ(count_files(out + "/scene-b/frames", ".png"), 2);
  EXPECT_TRUE(fs::exists(out + "/scene-a/frames/000002.png"));
  EXPECT_EQ(decode_media(out + "/v-scene-a.mp4").frames.size(), 3u);
  EXPECT_EQ(decode_media(out + "/v-scene-b.mp4").frames.size(), 2u);
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".mot3d-staging"), std::string::npos) << e.path();
  // One scene: the video under the name given; a sample range.
  const std::string one = root + "/one";
  const auto s = render_nuscenes("--dataroot '" + root + "' --version v1.0-tiny --results '" + results + "' --output '" + one +
                                 "' --size 64x64 --scenes scene-a --frames 1: --video '" + one + "/a.mp4' --quiet");
  ASSERT_EQ(s.rc, 0) << s.log;
  EXPECT_EQ(count_files(one + "/scene-a/frames", ".png"), 2);
  EXPECT_FALSE(fs::exists(one + "/scene-a/frames/000000.png"));
  EXPECT_EQ(decode_media(one + "/a.mp4").frames.size(), 2u);
  fs::remove_all(root);
}

TEST(NuScenesRenderCli, BadInputIsOneMessageAndLeavesNothing) {
  const std::string root = write_tiny_nuscenes_db("ns_bad");
  const std::string results = write_submission(root);
  const ns::Database db = ns::load_database(root, "v1.0-tiny");
  const std::string out = root + "/out";
  const std::string base = "--dataroot '" + root + "' --version v1.0-tiny --output '" + out + "' --size 64x64 --view bev ";
  // A results key that is a token but no sample of the database.
  {
    ns::Submission sub = ns::read_submission(results, ns::SubmissionKind::Tracking);
    sub.add_sample(token(7, 99), {});
    ns::write_tracking_submission(root + "/unknown.json", sub);
  }
  auto r = render_nuscenes(base + "--results '" + root + "/unknown.json'");
  EXPECT_EQ(r.rc, 1) << r.log;
  EXPECT_NE(r.log.find("mot3d: error: " + root + "/unknown.json:0: sample " + token_text(7, 99) + " is not in " + root +
                       "/v1.0-tiny (1 of the 6 samples of the submission are not)"),
            std::string::npos)
      << r.log;
  EXPECT_FALSE(fs::exists(out));
  // A sample of a rendered scene missing from the results.
  write_submission(root, /*with_scene_b=*/false, "part.json");
  r = render_nuscenes(base + "--results '" + root + "/part.json'");
  EXPECT_EQ(r.rc, 1) << r.log;
  EXPECT_NE(r.log.find(root + "/part.json: no entry for sample " + token_text(7, 3) + " of scene scene-b"),
            std::string::npos)
      << r.log;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(render_nuscenes(base + "--results '" + root + "/part.json' --scenes scene-a --quiet").rc, 0);
  fs::remove_all(out);
  // A truncated cloud: 27 bytes are not whole 20-byte points.
  const std::string cloud = cloud_path(db, 1);
  fs::create_directories(fs::path(cloud).parent_path());
  std::ofstream(cloud, std::ios::binary) << std::string(27, '\1');
  r = render_nuscenes(base + "--results '" + results + "'");
  EXPECT_EQ(r.rc, 1) << r.log;
  EXPECT_NE(r.log.find(cloud + ":0: file size 27 bytes is not a multiple of 20"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(out));
  // KITTI sources are not options of this format (a cloud, so that --points is of its kind).
  r = render_nuscenes(base + "--results '" + results + "' --points '" + cloud + "'");
  EXPECT_EQ(r.rc, 1) << r.log;
  EXPECT_NE(r.log.find("--points is not an option of --format nuscenes"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(root);
}

// The synthetic `basic` case (2 scenes x 40 samples, no clouds) with the devkit's tracking
// submission. BEV only, 9 px per metre, centred on the ego, ego forward up: a box edge
// at ego (x, y) is at column W/2 - 9 y, row H/2 - 9 x.
TEST(NuScenesRenderCli, SyntheticBasicCaseFramesAndBoxesWhereTheyBelong) {
  MOT3D_REQUIRE_SHARED("reference/nuscenes_synthetic/basic/tracking_pred.json");
  const std::string ref = shared_path("reference/nuscenes_synthetic/basic");
  const std::string tmp = temp_dir("ns_basic"), out = tmp + "/out";
  std::ofstream(tmp + "/style.yaml") << "view: bev\nground_z_m: 0\nhud: {show: false}\ngrid: {show: false}\n"
                                        "ego: {show: false}\npoints: {show: false}\n"
                                        "tracks: {labels: none, heading: false, trail_frames: 0}\n"
                                        "bev: {half_height_m: 40, ahead_m: 0}\n";
  const auto r = render_nuscenes("--dataroot '" + ref + "' --version v1.0-synthetic --results '" + ref +
                                 "/tracking_pred.json' --output '" + out + "' --size 720x720 --style '" + tmp + "/style.yaml'");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_NE(r.log.find("2 scenes, 80 frames (0 with a LIDAR_TOP cloud)"), std::string::npos) << r.log;
  const ns::Database db = ns::load_database(ref, "v1.0-synthetic");
  const ns::Submission sub = ns::read_submission(ref + "/tracking_pred.json", ns::SubmissionKind::Tracking);
  for (const auto& scene : db.scenes)
    EXPECT_EQ(count_files(out + "/" + scene.name + "/frames", ".png"), static_cast<int>(scene.samples.size())) << scene.name;

  const ns::Scene& scene = db.scenes[static_cast<std::size_t>(db.scene_index_by_name("scene-0003"))];
  std::map<std::string, std::int64_t> ids;  // the renderer's IDs: 1, 2, ... in order of appearance
  for (int smp : scene.samples)
    for (const auto& b : *sub.find(db.samples[static_cast<std::size_t>(smp)].token)) ids.emplace(b.tracking_id, static_cast<std::int64_t>(ids.size()) + 1);
  const int W = 720, H = 720;
  const double px_per_m = H / 80.0;
  // The colours the renderer gives them: identity colours fed frame by frame, kept clear of
  // the default ground-truth, detection and background colours.
  const viewer::Style defaults;
  viewer::IdentityColors identities;
  std::string previous;
  for (std::size_t f = 0; f < scene.samples.size(); ++f) {
    {
      std::vector<std::int64_t> shown;
      for (const auto& b : *sub.find(db.samples[static_cast<std::size_t>(scene.samples[f])].token))
        shown.push_back(ids.at(b.tracking_id));
      identities.update(static_cast<std::int64_t>(f), shown,
                        {defaults.ground_truth.color, defaults.detections.color, defaults.background});
    }
    char name[48];
    std::snprintf(name, sizeof name, "/frames/%06zu.png", f);
    const std::string rgb = decode_png_rgb(out + "/" + scene.name + name);
    ASSERT_EQ(rgb.size(), static_cast<std::size_t>(W * H * 3)) << name;
    EXPECT_NE(rgb, previous) << name << " is the same image as the frame before";
    previous = rgb;
    if (f % 13 != 0) continue;  // pixel checks on frames 0, 13, 26, 39
    const ns::Sample& s = db.samples[static_cast<std::size_t>(scene.samples[f])];
    const ns::LidarKeyframe& kf = db.lidar_of(s);
    // Whether colour c is within 2 levels somewhere within 2 px of the front edge's middle.
    auto edge_has = [&](const Box3D& b, viewer::Rgb c) {
      const double x = b.x + 0.5 * b.l * std::cos(b.yaw), y = b.y + 0.5 * b.l * std::sin(b.yaw);
      const int col = static_cast<int>(std::floor(W / 2.0 - px_per_m * y)), row = static_cast<int>(std::floor(H / 2.0 - px_per_m * x));
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
          const int u = col + dx, v = row + dy;
          if (u < 0 || v < 0 || u >= W || v >= H) continue;
          const auto* p = reinterpret_cast<const unsigned char*>(rgb.data()) + (static_cast<std::size_t>(v) * W + u) * 3;
          if (std::abs(p[0] - c.r) <= 2 && std::abs(p[1] - c.g) <= 2 && std::abs(p[2] - c.b) <= 2) return true;
        }
      return false;
    };
    auto in_view = [](const Box3D& b) { return std::abs(b.x) < 36 && std::abs(b.y) < 36; };
    int gt = 0, gt_found = 0, trk = 0, trk_found = 0;
    for (int ai : s.annotations) {
      const ns::Annotation& a = db.annotations[static_cast<std::size_t>(ai)];
      if (ns::tracking_class_of_category(db.category_of(a)->name).empty()) continue;
      const Box3D b = ns::to_ego(ns::to_box3d(a.translation, a.size, a.rotation), kf);
      if (!in_view(b)) continue;
      ++gt;
      gt_found += edge_has(b, {255, 96, 64});
    }
    for (const auto& sb : *sub.find(s.token)) {
      const Box3D b = ns::to_ego(ns::to_box3d(sb.translation, sb.size, sb.rotation), kf);
      if (!in_view(b)) continue;
      ++trk;
      trk_found += edge_has(b, identities.of(ids.at(sb.tracking_id)));
    }
    // Boxes drawn later can cover an edge; nearly all must show.
    EXPECT_GE(gt, 5) << name;
    EXPECT_GE(trk, 5) << name;
    EXPECT_GE(gt_found, 0.8 * gt) << name << ": ground-truth edges found " << gt_found << " of " << gt;
    EXPECT_GE(trk_found, 0.8 * trk) << name << ": track edges found " << trk_found << " of " << trk;
  }
  // Tracked by mot3d with a state export: tracklets, confidence and covariance drawn.
  ASSERT_EQ(run_shell("'" MOT3D_BINARY "' track --format nuscenes --dataroot '" + ref + "' --version v1.0-synthetic --detections '" +
                      ref + "/detections.json' --scenes scene-0003 --output " + tmp + "/t.json --export-states " + tmp +
                      "/states --quiet"),
            0);
  const auto st = render_nuscenes("--dataroot '" + ref + "' --version v1.0-synthetic --results " + tmp + "/t.json --states " +
                                  tmp + "/states --scenes scene-0003 --output " + tmp + "/st --size 640x360");
  ASSERT_EQ(st.rc, 0) << st.log;
  EXPECT_NE(st.log.find("1 scene, 40 frames"), std::string::npos) << st.log;
  EXPECT_EQ(count_files(tmp + "/st/scene-0003/frames", ".png"), 40);
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace mot3d::test
