// The `seed` preset against the seed paper's own code (quan-dao/track_with_confidence) on the
// KITTI train split: per class, sAMOTA and MOTA within 0.5 points of its `twc` rows in
// ../shared/reference/kitti_train/metrics.json, and its output boxes reproduced (same frame,
// 3D IoU >= 0.9, one to one) with the same identities. And the default `kitti` preset against
// `seed` through the cross-validation rule (leave one sequence out, every class x IoU cell).
// Skipped without ../shared.
#include "shared_data.hpp"

#include "mot3d/config.hpp"
#include "mot3d/eval.hpp"
#include "mot3d/eval/crossval.hpp"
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

// The default `kitti` against `seed` through the cross-validation rule (docs/tracker.md): over
// the class x IoU cells, leave one sequence out, the paired sAMOTA difference averaged over the
// cells is positive with its 95 % interval above 0, and no cell's interval lies below 0. Both
// presets are tracked here, so the test follows the code.
TEST(KittiTrain, DefaultPresetIsAdmittedAgainstSeed) {
  MOT3D_REQUIRE_SHARED(std::string(kRef) + "/tracks/twc_Car");
  MOT3D_REQUIRE_SHARED("data/kitti/detection");
  eval::CrossvalSetup setup;
  setup.gt_dir = test::shared_path("data/kitti/label_02");
  for (const auto& e : eval::read_seqmap(test::shared_path(std::string(kRef) + "/seqmap.train")))
    setup.sequences.push_back(e.name);
  setup.folds = eval::leave_one_sequence_out(setup.sequences);
  setup.cells = eval::box_quality_cells();
  std::vector<eval::CandidateResults> candidates{{"seed", {}}, {"kitti", {}}};
  const TrackerConfig configs[] = {seed_preset(), kitti_preset()};
  for (std::size_t k = 0; k < 2; ++k) {
    candidates[k].per_sequence.resize(setup.sequences.size());
    for (Category c : {Category::Car, Category::Pedestrian, Category::Cyclist}) {
      const ClassRun run = run_class(c, configs[k]);
      for (std::size_t s = 0; s < setup.sequences.size(); ++s) {
        auto& out = candidates[k].per_sequence[s];
        out.insert(out.end(), run.data[s].results.begin(), run.data[s].results.end());
        std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.frame < b.frame; });
      }
    }
  }
  const auto report = eval::score_crossval(setup, eval::load_crossval_ground_truth(setup), candidates, 2);
  const eval::CandidateReport& kitti = report.candidates[1];
  EXPECT_TRUE(kitti.decision.admitted) << kitti.decision.reason;
  EXPECT_EQ(report.candidates[0].cells[0].folds.size(), 9u);  // Car folds
}

}  // namespace
