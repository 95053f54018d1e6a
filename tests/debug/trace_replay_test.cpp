// The trace re-read through the API reproduces the tracker's output: every reported
// (frame, ID) is rebuilt from the trace's decisions alone, and nothing else is.
#include "scene.hpp"

#include "mot3d/debug/trace_index.hpp"
#include "mot3d/io/trace_io.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <set>

using namespace mot3d;
using namespace mot3d::test;

namespace {

// A busy scene: 6 cars on crossing paths with random detection drop-outs and clutter,
// so that births, terminations, misses, extensions and local matches all happen.
Scene busy_scene() {
  Scene sc;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> n(0, 0.05);
  for (int f = 0; f < 120; ++f) {
    std::vector<SceneObject> objs;
    for (int k = 0; k < 6; ++k) {
      const double t = f * 0.1, yaw = 0.5 * k;
      Box3D b = box_at(Category::Car, 10 * k - 25 + 6 * t * std::cos(yaw) + n(rng), 3 * k - 8 + 6 * t * std::sin(yaw) + n(rng), yaw);
      SceneObject o{k + 1, Category::Car, b};
      o.detected = u(rng) > 0.2;
      objs.push_back(o);
    }
    if (u(rng) < 0.3) {
      SceneObject clutter{99, Category::Car, box_at(Category::Car, 40 * u(rng) - 20, 40 * u(rng) - 20)};
      clutter.labelled = false;
      objs.push_back(clutter);
    }
    sc.frames.push_back(objs);
  }
  return sc;
}

std::set<std::pair<int, int>> reported_by_tracker(const SceneRun& r) {
  std::set<std::pair<int, int>> out;
  for (const FrameResult& fr : r.frames)
    for (const TrackReport& t : fr.tracks)
      if (t.reported) out.emplace(static_cast<int>(fr.frame), static_cast<int>(t.id));
  return out;
}

}  // namespace

TEST(TraceReplay, RebuildsExactlyWhatTheTrackerReported) {
  const SceneRun r = run_scene(busy_scene(), "replay");
  // Re-read from the file, not the in-memory copy.
  std::vector<FrameTrace> frames;
  for (auto& f : io::read_trace(r.trace + "/0000.trace.jsonl")) frames.push_back(std::move(f.trace));
  const debug::TraceIndex index(frames);
  std::set<std::pair<int, int>> rebuilt;
  std::set<std::string> events;
  for (const auto& t : debug::reported_from_trace(index)) rebuilt.emplace(static_cast<int>(t.frame), static_cast<int>(t.id));
  for (const auto& t : frames)
    for (const auto& d : t.decisions) events.insert(to_string(d.event));
  const auto truth = reported_by_tracker(r);
  ASSERT_GT(truth.size(), 300u);
  EXPECT_EQ(rebuilt, truth);
  // The detection each reported track holds is the one the tracker says.
  for (const FrameResult& fr : r.frames) {
    const debug::FrameState* s = index.at(fr.frame);
    ASSERT_NE(s, nullptr);
    for (const TrackReport& t : fr.tracks) {
      ASSERT_TRUE(s->after.count(t.id)) << "frame " << fr.frame << " id " << t.id;
      EXPECT_EQ(s->after.at(t.id).detection, t.detection_index);
    }
    EXPECT_EQ(s->after.size(), fr.tracks.size()) << "frame " << fr.frame;
  }
  for (const char* e : {"local_match", "extend", "terminate", "birth", "missed"}) EXPECT_TRUE(events.count(e)) << e;
  // And the KITTI result file agrees with it.
  const auto check = debug::check_results_against_trace(index, r.results_written, Category::Car);
  EXPECT_TRUE(check.ok()) << check.summary("0000");
  EXPECT_EQ(check.compared, static_cast<long>(truth.size()));
}

TEST(TraceReplay, ATamperedTraceIsCaught) {
  const SceneRun r = run_scene(busy_scene(), "tamper");
  std::vector<FrameTrace> frames = r.traces;
  // Drop the first local match of frame 50: that box is no longer rebuilt.
  auto& d = frames[50].decisions;
  auto it = std::find_if(d.begin(), d.end(), [](const TraceDecision& x) { return x.event == TraceEvent::LocalMatch; });
  ASSERT_NE(it, d.end());
  const int id = static_cast<int>(it->track_id);
  d.erase(it);
  const auto check = debug::check_results_against_trace(debug::TraceIndex(frames), r.results_written, Category::Car);
  EXPECT_FALSE(check.ok());
  ASSERT_EQ(check.missing_in_trace.size(), 1u);
  EXPECT_EQ(check.missing_in_trace[0], std::make_pair(50, id));
  // find_failures turns the mismatch into a warning.
  io::TraceWriter w(r.trace + "/0000.trace.jsonl");
  for (const auto& f : frames) w.write("0000", f);
  w.commit();
  const auto rep = inspect_scene(r, Category::Car);
  ASSERT_EQ(rep.warnings.size(), 1u);
  EXPECT_NE(rep.warnings[0].find("1 not reproduced"), std::string::npos) << rep.warnings[0];
}

TEST(TraceReplay, OnlyHighCannotBeRebuilt) {
  debug::TraceIndex index;
  OutputPolicy p;
  p.only_high = true;
  EXPECT_THROW(debug::reported_from_trace(index, p), std::invalid_argument);
}

TEST(TraceReplay, KittiTrainRunIsReproducedByItsTrace) {
  MOT3D_REQUIRE_SHARED("data/kitti/detection");
  const std::string out = temp_dir("debug_kitti");
  const std::string cmd = std::string(MOT3D_BINARY) + " track --detections " + shared_path("data/kitti/detection") +
                          " --category all --sequences 0000,0005,0020 --quiet --output " + out + "/res --trace " +
                          out + "/trace > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const std::string seq : {"0000", "0005", "0020"}) {
    std::vector<FrameTrace> frames;
    for (auto& f : io::read_trace(out + "/trace/" + seq + ".trace.jsonl")) frames.push_back(std::move(f.trace));
    const auto check = debug::check_results_against_trace(debug::TraceIndex(frames),
                                                          io::read_kitti_tracking(out + "/res/" + seq + ".txt"));
    EXPECT_TRUE(check.ok()) << check.summary(seq);
    EXPECT_GT(check.compared, 500);
  }
}
