// Simulate -> track -> evaluate with the built binary.
#include "run_binary.hpp"
#include "mot3d/io/kitti.hpp"
#include "mot3d/sim/scenario_yaml.hpp"
#include "mot3d/sim/simulator.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace mot3d::sim {
namespace {

namespace fs = std::filesystem;
using mot3d::test::slurp;
int run(const std::string& args, const std::string& log) { return mot3d::test::run_mot3d(args, log); }

std::string example(const std::string& name) {
  return std::string(MOT3D_SOURCE_DIR) + "/examples/scenarios/" + name;
}

// Simulates (no clouds) and tracks; false when a step failed (already reported).
bool simulate_and_track(const std::string& dir, const std::string& scenario, const std::string& extra,
                        const std::string& tracks) {
  const std::string scen = scenario.empty() ? "" : " --scenario '" + scenario + "'";
  const int s = run("simulate" + scen + " --output '" + dir + "/data' --no-clouds --quiet", dir + "/sim.log");
  EXPECT_EQ(s, 0) << slurp(dir + "/sim.log");
  const int t = run("track --format kitti --detections '" + dir + "/data/detection' --category all --output '" +
                        tracks + "' --calib '" + dir + "/data/calib' --poses '" + dir + "/data/poses' --quiet " + extra,
                    dir + "/track.log");
  EXPECT_EQ(t, 0) << slurp(dir + "/track.log");
  return t == 0;
}

// The metrics of one class from `mot3d eval --json`.
nlohmann::json metrics(const std::string& dir, const std::string& results,
                                      const std::string& cls) {
  const std::string json = results + "/metrics_" + cls + ".json";
  const int e = run("eval --format kitti --gt '" + dir + "/data/label_02' --results '" + results +
                        "' --category " + cls + " --iou 0.25 --quiet --json '" + json + "'",
                    dir + "/eval.log");
  EXPECT_EQ(e, 0) << slurp(dir + "/eval.log");
  return nlohmann::json::parse(slurp(json))["classes"][0];
}

// The most frequent result track id matched (bottom-centre within 1.5 m, same type) to
// GT track `gt_id` over frames [from, to].
int dominant_id(const std::vector<io::KittiObject>& gt, const std::vector<io::KittiObject>& res, int gt_id,
                int from, int to, int* matched) {
  std::map<int, int> votes;
  *matched = 0;
  for (const auto& g : gt) {
    if (g.track_id != gt_id || g.frame < from || g.frame > to) continue;
    for (const auto& r : res)
      if (r.frame == g.frame && r.type == g.type && std::hypot(r.box.x - g.box.x, r.box.z - g.box.z) < 1.5) {
        ++votes[r.track_id];
        ++*matched;
        break;
      }
  }
  int best = -1, n = 0;
  for (const auto& [id, c] : votes)
    if (c > n) best = id, n = c;
  return best;
}

TEST(EndToEnd, OcclusionKeepsTheIdentity) {
  const std::string dir = test::temp_dir("e2e_occ");
  ASSERT_TRUE(simulate_and_track(dir, example("occlusion.yaml"), "", dir + "/tracks"));
  const auto gt = io::read_kitti_tracking(dir + "/data/label_02/0000.txt");
  const auto res = io::read_kitti_tracking(dir + "/tracks/0000.txt");
  // The hidden stretch of GT track 0 (occlusion level 3), from the labels themselves.
  int first_hidden = -1, last_hidden = -1;
  for (const auto& g : gt)
    if (g.track_id == 0 && g.occluded == 3) {
      if (first_hidden < 0) first_hidden = g.frame;
      last_hidden = g.frame;
    }
  ASSERT_GE(last_hidden - first_hidden, 10) << "the scenario must hide the car for over a second";
  int n_before = 0, n_after = 0;
  const int before = dominant_id(gt, res, 0, first_hidden - 12, first_hidden - 1, &n_before);
  const int after = dominant_id(gt, res, 0, last_hidden + 1, last_hidden + 12, &n_after);
  EXPECT_GE(n_before, 8) << "tracked before the occlusion";
  EXPECT_GE(n_after, 8) << "tracked again after it";
  EXPECT_EQ(before, after) << "track id changed across the occlusion (frames " << first_hidden << "-"
                           << last_hidden << ")";
  fs::remove_all(dir);
}

// Oracle association: the simulator's own detections with the GT track id of the actor
// they came from (false positives get fresh ids). A tracker cannot beat its MOTA by much
// (it reports only associated tracklets), so it is the yardstick for the threshold.
void write_oracle(const Scenario& s, std::uint64_t seed, const std::string& dir) {
  fs::create_directories(dir);
  const Simulator sim(s, seed);
  std::vector<io::KittiObject> out;
  int fresh = 100000;
  for (int f = 0; f < sim.num_frames(); ++f)
    for (const auto& d : sim.frame(f, false).detections) {
      io::KittiObject o;
      o.frame = f;
      o.track_id = d.actor >= 0 ? d.actor : fresh++;
      o.type = to_string(d.detection.category);
      o.box = io::ground_to_camera(d.detection.box);
      o.alpha = io::observation_angle(o.box);
      o.image_box = *d.detection.image_box;
      o.score = d.detection.score;
      out.push_back(o);
    }
  io::write_kitti_tracking(dir + "/0000.txt", out);
}

TEST(EndToEnd, IntersectionMotaNearTheOracleAndCtrvBeatsCv) {
  const std::string dir = test::temp_dir("e2e_inter");
  ASSERT_TRUE(simulate_and_track(dir, "", "", dir + "/tracks"));
  const auto tracked = metrics(dir, dir + "/tracks", "Car");
  const Scenario s = default_scenario();
  write_oracle(s, s.seed, dir + "/oracle");
  const double oracle = metrics(dir, dir + "/oracle", "Car")["MOTA"].get<double>();
  const double mota = tracked["MOTA"].get<double>();
  std::cout << "[ intersection Car ] tracker MOTA " << mota << ", oracle association MOTA " << oracle << "\n";
  // Measured at seed 7: oracle 0.68, tracker 0.69 (seeds 1-5: tracker 0.68-0.76). The
  // oracle is bounded by the detector: occluded, distant and partly hidden cars are
  // missed (recall ~0.72). 0.5 leaves room for switches and the first unreported frame
  // of each tracklet, yet fails if association or the camera-frame output go wrong
  // (a frame or axis error drops MOTA below 0).
  EXPECT_GT(mota, 0.5);
  EXPECT_GT(mota, oracle - 0.15);

  // Constant turn rate vs constant velocity on the turning cars: the filtered boxes of
  // CTRV fit better (MOTP +0.03..0.04, HOTA +0.02..0.04 over seeds 1-5; MOTA is equal
  // because the same detections are matched either way).
  const std::string cv_dir = dir + "/tracks_cv";
  ASSERT_EQ(run("track --format kitti --detections '" + dir + "/data/detection' --category Car --output '" + cv_dir +
                    "' --poses '" + dir + "/data/poses' --quiet --cv-only",
                dir + "/track_cv.log"),
            0)
      << slurp(dir + "/track_cv.log");
  const auto cv = metrics(dir, cv_dir, "Car");
  std::cout << "[ intersection Car ] MOTP CTRV " << tracked["MOTP"] << " CV " << cv["MOTP"] << ", HOTA CTRV "
            << tracked["HOTA"] << " CV " << cv["HOTA"] << "\n";
  EXPECT_GT(tracked["MOTP"].get<double>(), cv["MOTP"].get<double>() + 0.01);
  EXPECT_GT(tracked["HOTA"].get<double>(), cv["HOTA"].get<double>());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mot3d::sim
