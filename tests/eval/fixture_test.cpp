// The evaluator on the committed fixture (tests/eval/fixture): two hand-made sequences
// whose expected metrics were computed by AB3DMOT's unmodified evaluate.py, and HOTA by
// TrackEval's (see the fixture's README.md). Needs nothing outside the repository.
#include "eval_test_util.hpp"
#include "mot3d/eval.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>

using namespace mot3d;
using nlohmann::json;

namespace {

const std::string kFixture = std::string(MOT3D_SOURCE_DIR) + "/tests/eval/fixture";

json expected() {
  std::ifstream in(kFixture + "/expected.json");
  EXPECT_TRUE(in.good()) << kFixture << "/expected.json missing";
  return json::parse(in);
}

std::vector<eval::SequenceData> fixture_sequences() {
  eval::KittiEvalRequest req;
  req.gt_dir = kFixture + "/label_02";
  req.results_dir = kFixture + "/results";
  req.seqmap = kFixture + "/seqmap";
  std::vector<std::string> warnings;
  auto data = eval::load_kitti_sequences(req, &warnings);
  EXPECT_TRUE(warnings.empty());
  return data;
}

using test::expect_fraction;  // 4 printed decimals

void expect_pass(const eval::ClearMot& c, const json& ref) {
  expect_fraction("MOTA", c.mota, ref["MOTA"]);
  expect_fraction("MOTP", c.motp, ref["MOTP"]);
  expect_fraction("MT", c.mt, ref["MT"]);
  expect_fraction("ML", c.ml, ref["ML"]);
  expect_fraction("F1", c.f1, ref["F1"]);
  expect_fraction("Recall", c.recall, ref["Recall"]);
  expect_fraction("FAR", c.far, ref["FAR"]);
  EXPECT_EQ(c.ids, ref["IDS"].get<long>());
  EXPECT_EQ(c.frag, ref["FRAG"].get<long>());
  EXPECT_EQ(c.tp, ref["TP"].get<long>());
  EXPECT_EQ(c.fp, ref["FP"].get<long>());
  EXPECT_EQ(c.fn, ref["FN"].get<long>());
}

}  // namespace

TEST(EvalFixture, EveryMetricAgreesWithTheReferenceEvaluator) {
  const json ref = expected();
  const auto data = fixture_sequences();
  ASSERT_EQ(data.size(), 2u);
  ASSERT_EQ(ref["evaluations"].size(), 6u);  // car, pedestrian, cyclist at 3D IoU 0.25 and 0.5
  for (const auto& e : ref["evaluations"]) {
    eval::EvalOptions o;
    o.category = category_from_string(e["class"].get<std::string>());
    o.iou_threshold = e["iou"];
    SCOPED_TRACE(e["class"].get<std::string>() + " @ " + std::to_string(o.iou_threshold));
    const eval::ClassResult r = eval::evaluate_class(data, o);
    expect_fraction("sAMOTA", r.samota, e["sAMOTA"]);
    expect_fraction("AMOTA", r.amota, e["AMOTA"]);
    expect_fraction("AMOTP", r.amotp, e["AMOTP"]);

    // Every recall-point pass, in order: threshold, recall point and its row.
    const auto& rows = e["recall_points"];
    ASSERT_EQ(r.recall_points.size(), rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      SCOPED_TRACE("recall point " + std::to_string(i + 1));
      const eval::ClearMot& c = r.recall_points[i];
      EXPECT_NEAR(c.threshold, rows[i]["threshold"].get<double>(), 5e-7);  // printed with %f
      EXPECT_NEAR(c.recall_point, rows[i]["recall_point"].get<double>(), 5e-7);
      expect_fraction("sMOTA", c.smota, rows[i]["sMOTA"]);
      expect_fraction("Prec", c.precision, rows[i]["Prec"]);
      expect_pass(c, rows[i]);
    }

    // The best-MOTA pass with every count of its summary block.
    const json& b = e["best"];
    const eval::ClearMot& c = r.best;
    expect_pass(c, b);  // same keys as a recall-point row
    expect_fraction("Precision", c.precision, b["Precision"]);
    expect_fraction("MOTAL", c.motal, b["MOTAL"]);
    expect_fraction("MODA", c.moda, b["MODA"]);
    expect_fraction("MODP", c.modp, b["MODP"]);
    expect_fraction("PT", c.pt, b["PT"]);
    EXPECT_EQ(c.ignored_tp, b["ignored_TP"].get<long>());
    EXPECT_EQ(c.ignored_fn, b["ignored_FN"].get<long>());
    EXPECT_EQ(r.gt_total, b["GT_total"].get<long>());
    EXPECT_EQ(c.gt_ignored, b["GT_ignored"].get<long>());
    EXPECT_EQ(r.gt_trajectories, b["GT_trajectories"].get<long>());
    EXPECT_EQ(c.tracker_boxes, b["TRK_total"].get<long>());
    EXPECT_EQ(c.tracker_ignored, b["TRK_ignored"].get<long>());
    EXPECT_EQ(r.tracker_trajectories, b["TRK_trajectories"].get<long>());

    // HOTA (all result boxes): TrackEval's HOTA class on evaluate.py's first-pass ignore
    // decisions, full double precision; our sums may round differently in the last bits.
    const json& h = e["hota"];
    const eval::Hota& m = r.hota;
    EXPECT_NEAR(m.hota, h["HOTA"].get<double>(), 1e-9);
    EXPECT_NEAR(m.deta, h["DetA"].get<double>(), 1e-9);
    EXPECT_NEAR(m.assa, h["AssA"].get<double>(), 1e-9);
    EXPECT_NEAR(m.loca, h["LocA"].get<double>(), 1e-9);
    EXPECT_NEAR(m.detre, h["DetRe"].get<double>(), 1e-9);
    EXPECT_NEAR(m.detpr, h["DetPr"].get<double>(), 1e-9);
    EXPECT_NEAR(m.assre, h["AssRe"].get<double>(), 1e-9);
    EXPECT_NEAR(m.asspr, h["AssPr"].get<double>(), 1e-9);
    for (int a = 0; a < eval::kHotaAlphas; ++a) {
      EXPECT_EQ(m.tp_a[a], h["HOTA_TP"][a].get<long>()) << "alpha " << a;
      EXPECT_EQ(m.fn_a[a], h["HOTA_FN"][a].get<long>()) << "alpha " << a;
      EXPECT_EQ(m.fp_a[a], h["HOTA_FP"][a].get<long>()) << "alpha " << a;
    }
  }
}

// The fixture exercises what it claims to: every case of the README shows up in the
// reference's own counts (so a fixture edit that loses a case fails here).
TEST(EvalFixture, ReferenceCountsCoverEveryCase) {
  const json ref = expected();
  bool ids = false, frag = false, ignored_tp = false, ignored_fn = false, ignored_trk = false, no_positive_mota = false;
  for (const auto& e : ref["evaluations"]) {
    const json& b = e["best"];
    ids = ids || b["IDS"].get<long>() >= 3;
    frag = frag || b["FRAG"].get<long>() >= 4;
    ignored_tp = ignored_tp || b["ignored_TP"].get<long>() > 0;
    ignored_fn = ignored_fn || b["ignored_FN"].get<long>() > 0;
    ignored_trk = ignored_trk || b["TRK_ignored"].get<long>() > 0;
    no_positive_mota = no_positive_mota || b["MOTA"].get<double>() < 0;
  }
  EXPECT_TRUE(ids && frag && ignored_tp && ignored_fn && ignored_trk && no_positive_mota);
}
