// The `seed` preset against the seed paper's own code (quan-dao/track_with_confidence) on the
// KITTI train split: per class, sAMOTA and MOTA within 0.5 points of its `twc` rows in
// ../shared/reference/kitti_train/metrics.json, and its output boxes reproduced (same frame,
// 3D IoU >= 0.9, one to one) with the same identities. And the default `kitti` preset against
// `seed` sequence by sequence (leave-one-sequence-out: nothing is fitted, every sequence is a
// fold). Skipped without ../shared.
#include "shared_data.hpp"

#include "mot3d/config.hpp"
#include "mot3d/eval.hpp"
#include "mot3d/eval/iou.hpp"
#include "mot3d/io/kitti.hpp"
#include "mot3d/pipeline/track_sequence.hpp"
#include "mot3d/tracker.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <tuple>

using namespace mot3d;
using nlohmann::json;

namespace {

const char* kRef = "reference/kitti_train";

struct ClassRun {
  std::vector<eval::SequenceData> data;  // GT plus our results
  std::map<std::string, std::vector<io::KittiObject>> reference;  // the official code's output
};

// Tracks one class over the train sequences (seed preset unless told), and loads the official
// code's output for it.
ClassRun run_class(Category c, const TrackerConfig& config = seed_preset()) {
  const std::string name = to_string(c);
  eval::KittiEvalRequest req;
  req.gt_dir = test::shared_path("data/kitti/label_02");
  req.results_dir = test::shared_path(std::string(kRef) + "/tracks/twc_" + name);
  req.seqmap = test::shared_path(std::string(kRef) + "/seqmap.train");
  req.categories = {c};
  ClassRun run;
  run.data = eval::load_kitti_sequences(req, nullptr);
  Tracker tracker(config);
  for (auto& s : run.data) {
    run.reference[s.name] = s.results;
    pipeline::SequenceInput in;
    in.name = s.name;
    in.detections = io::read_kitti_detections(
        test::shared_path("data/kitti/detection/pointrcnn_" + name + "/" + s.name + ".txt"));
    in.num_frames = s.last_frame + 1;
    in.calib = io::read_kitti_calib(test::shared_path("data/kitti/calib/" + s.name + ".txt"));
    s.results = pipeline::track_sequence(tracker, in).results;
  }
  return run;
}

json twc_row(Category c) {
  std::string cls = to_string(c);
  std::transform(cls.begin(), cls.end(), cls.begin(), [](unsigned char ch) { return std::tolower(ch); });
  std::ifstream in(test::shared_path(std::string(kRef) + "/metrics.json"));
  for (const auto& row : json::parse(in))
    if (row["tracker"] == "twc" && row["class"] == cls) return row;
  return {};
}

// Reference boxes with one of ours in the same frame at IoU >= 0.9 (greedy by IoU, one to
// one), and how many of those pairs follow the most common (reference id -> our id) mapping.
struct Reproduction {
  long reference = 0, matched = 0, consistent = 0;
};

Reproduction reproduction(const ClassRun& run) {
  Reproduction r;
  for (const auto& s : run.data) {
    std::map<int, std::vector<const io::KittiObject*>> ours, ref;
    for (const auto& o : s.results) ours[o.frame].push_back(&o);
    for (const auto& o : run.reference.at(s.name)) ref[o.frame].push_back(&o);
    std::map<std::pair<int, int>, long> pairs;
    for (const auto& [frame, refs] : ref) {
      r.reference += static_cast<long>(refs.size());
      std::vector<std::tuple<double, std::size_t, std::size_t>> cand;
      const auto& mine = ours[frame];
      for (std::size_t i = 0; i < refs.size(); ++i)
        for (std::size_t j = 0; j < mine.size(); ++j) {
          const double v = eval::iou_3d(refs[i]->box, mine[j]->box);
          if (v >= 0.9) cand.emplace_back(-v, i, j);
        }
      std::sort(cand.begin(), cand.end());
      std::vector<char> used_r(refs.size(), 0), used_o(mine.size(), 0);
      for (const auto& [v, i, j] : cand) {
        if (used_r[i] || used_o[j]) continue;
        used_r[i] = used_o[j] = 1;
        ++r.matched;
        ++pairs[{refs[i]->track_id, mine[j]->track_id}];
      }
    }
    std::map<int, long> best;
    for (const auto& [ids, n] : pairs) best[ids.first] = std::max(best[ids.first], n);
    for (const auto& [id, n] : best) r.consistent += n;
  }
  return r;
}

class SeedPreset : public ::testing::TestWithParam<Category> {};

TEST_P(SeedPreset, AgreesWithTheOfficialCode) {
  MOT3D_REQUIRE_SHARED(std::string(kRef) + "/metrics.json");
  MOT3D_REQUIRE_SHARED(std::string(kRef) + "/tracks/twc_Car");
  MOT3D_REQUIRE_SHARED("data/kitti/detection");
  const Category c = GetParam();
  const ClassRun run = run_class(c);
  const json ref = twc_row(c);
  ASSERT_FALSE(ref.is_null()) << "no twc row for " << to_string(c);

  eval::EvalOptions o;
  o.category = c;
  o.iou_threshold = ref["iou"];
  o.compute_hota = false;
  const eval::ClassResult r = eval::evaluate_class(run.data, o);
  EXPECT_NEAR(r.samota, ref["sAMOTA"].get<double>(), 0.005) << "sAMOTA";
  EXPECT_NEAR(r.best.mota, ref["MOTA"].get<double>(), 0.005) << "MOTA";

  const Reproduction rep = reproduction(run);
  ASSERT_GT(rep.reference, 0);
  EXPECT_GE(static_cast<double>(rep.matched), 0.95 * static_cast<double>(rep.reference))
      << rep.matched << " of " << rep.reference << " reference boxes reproduced";
  EXPECT_GE(static_cast<double>(rep.consistent), 0.99 * static_cast<double>(rep.matched))
      << rep.consistent << " of " << rep.matched << " matched boxes with the reference's identities";
}

INSTANTIATE_TEST_SUITE_P(KittiTrain, SeedPreset,
                         ::testing::Values(Category::Car, Category::Pedestrian, Category::Cyclist),
                         [](const auto& info) { return std::string(to_string(info.param)); });

// Held-out sAMOTA of each sequence that has counted GT of the class (bench/crossval.sh's folds).
std::map<std::string, double> fold_samota(const ClassRun& run, Category c) {
  std::map<std::string, double> out;
  eval::EvalOptions o;
  o.category = c;
  o.iou_threshold = 0.25;
  o.compute_hota = false;
  for (const auto& s : run.data) {
    const eval::ClassResult r = eval::evaluate_class({s}, o);
    if (r.best.gt_counted > 0) out[s.name] = r.samota;
  }
  return out;
}

class DefaultPreset : public ::testing::TestWithParam<Category> {};

// The rule a setting must pass to enter the default (docs/tracker.md): a higher mean over the
// folds, and more folds won than lost (folds where both are equal decide nothing). Both presets
// are tracked here, so the test follows the code.
TEST_P(DefaultPreset, BeatsSeedAcrossHeldOutSequences) {
  MOT3D_REQUIRE_SHARED(std::string(kRef) + "/tracks/twc_Car");
  MOT3D_REQUIRE_SHARED("data/kitti/detection");
  const Category c = GetParam();
  const auto ours = fold_samota(run_class(c, kitti_preset()), c);
  const auto seed = fold_samota(run_class(c, seed_preset()), c);
  ASSERT_EQ(ours.size(), seed.size());
  ASSERT_GE(ours.size(), 5u);
  double sum_ours = 0, sum_seed = 0;
  int wins = 0, losses = 0;
  for (const auto& [name, v] : ours) {
    const double b = seed.at(name);
    sum_ours += v;
    sum_seed += b;
    if (v > b + 1e-9) ++wins;
    if (v < b - 1e-9) ++losses;
  }
  EXPECT_GT(sum_ours, sum_seed) << "mean sAMOTA " << sum_ours / ours.size() << " vs seed " << sum_seed / seed.size();
  EXPECT_GT(wins, losses) << wins << " folds won, " << losses << " lost of " << ours.size();
}

INSTANTIATE_TEST_SUITE_P(KittiTrain, DefaultPreset,
                         ::testing::Values(Category::Car, Category::Pedestrian, Category::Cyclist),
                         [](const auto& info) { return std::string(to_string(info.param)); });

}  // namespace
