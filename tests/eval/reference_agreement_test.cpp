// Agreement with the reference evaluator (AB3DMOT evaluate.py) on the KITTI train
// split: every class/IoU in ../shared/reference/kitti_train/metrics.json, the GT
// self-check row, and the drift-free diagnostic variant. Skipped without ../shared.
#include "eval_test_util.hpp"
#include "shared_data.hpp"

#include "mot3d/eval.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

using namespace mot3d;
using nlohmann::json;

namespace {

const char* kRef = "reference/kitti_train";

json load_json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

Category category_of(const std::string& name) { return category_from_string(name); }

using test::expect_fraction;  // 4 printed decimals

void compare(const eval::ClassResult& r, const json& ref, bool details) {
  const auto& b = r.best;
  expect_fraction("sAMOTA", r.samota, ref["sAMOTA"]);
  expect_fraction("AMOTA", r.amota, ref["AMOTA"]);
  expect_fraction("AMOTP", r.amotp, ref["AMOTP"]);
  expect_fraction("MOTA", b.mota, ref["MOTA"]);
  expect_fraction("MOTP", b.motp, ref["MOTP"]);
  expect_fraction("MT", b.mt, ref["MT"]);
  expect_fraction("ML", b.ml, ref["ML"]);
  expect_fraction("Recall", b.recall, ref["Recall"]);
  expect_fraction("Precision", b.precision, ref["Precision"]);
  expect_fraction("F1", b.f1, ref["F1"]);
  EXPECT_EQ(b.ids, ref["IDS"].get<long>());
  EXPECT_EQ(b.frag, ref["FRAG"].get<long>());
  EXPECT_EQ(b.fp, ref["FP"].get<long>());
  EXPECT_EQ(b.fn, ref["FN"].get<long>());
  EXPECT_EQ(b.tp, ref["TP"].get<long>());
  EXPECT_EQ(r.gt_total, ref["GT"].get<long>());
  EXPECT_EQ(b.tracker_boxes, ref["TRK"].get<long>());
  if (!details) return;
  const json& d = ref["details"];
  expect_fraction("MODA", b.moda, d["MODA"]);
  expect_fraction("MODP", b.modp, d["MODP"]);
  expect_fraction("MOTAL", b.motal, d["MOTAL"]);
  expect_fraction("FAR", b.far, d["FAR"]);
  expect_fraction("PT", b.pt, d["PT"]);
  EXPECT_EQ(b.ignored_tp, d["ignored_TP"].get<long>());
  EXPECT_EQ(b.ignored_fn, d["ignored_FN"].get<long>());
  EXPECT_EQ(b.gt_ignored, d["GT_ignored"].get<long>());
  EXPECT_EQ(b.gt_counted, d["GT_counted"].get<long>());
  EXPECT_EQ(r.gt_trajectories, d["GT_trajectories"].get<long>());
  EXPECT_EQ(b.tracker_ignored, d["TRK_ignored"].get<long>());
  EXPECT_EQ(r.tracker_trajectories, d["TRK_trajectories"].get<long>());
  EXPECT_EQ(static_cast<long>(r.recall_points.size()), d["n_recall_points"].get<long>());
  EXPECT_NEAR(r.best_threshold, d["best_mota_threshold"].get<double>(), 5e-6);
  EXPECT_NEAR(r.best_recall_point, d["best_mota_recall_point"].get<double>(), 1e-9);
}

eval::KittiEvalRequest request(const std::string& results) {
  eval::KittiEvalRequest req;
  req.gt_dir = test::shared_path("data/kitti/label_02");
  req.results_dir = results;
  req.seqmap = test::shared_path(std::string(kRef) + "/seqmap.train");
  return req;
}

void run_rows(const json& rows, bool drift) {
  const auto data = eval::load_kitti_sequences(request(test::shared_path(std::string(kRef) + "/tracks/ab3dmot")), nullptr);
  int compared = 0;
  for (const auto& row : rows) {
    if (row["tracker"] != "ab3dmot") continue;
    eval::EvalOptions o;
    o.category = category_of(row["class"]);
    o.iou_threshold = row["iou"];
    o.reproduce_score_drift = drift;
    o.compute_hota = false;
    SCOPED_TRACE(row["class"].get<std::string>() + " @ " + std::to_string(o.iou_threshold));
    compare(eval::evaluate_class(data, o), row, drift);
    ++compared;
  }
  EXPECT_EQ(compared, 7);
}

}  // namespace

TEST(ReferenceAgreement, Ab3dmotTrainEveryClassAndIoU) {
  MOT3D_REQUIRE_SHARED(std::string(kRef) + "/metrics.json");
  MOT3D_REQUIRE_SHARED("data/kitti/label_02");
  run_rows(load_json(test::shared_path(std::string(kRef) + "/metrics.json")), true);
}

TEST(ReferenceAgreement, DriftFreeDiagnosticVariant) {
  MOT3D_REQUIRE_SHARED(std::string(kRef) + "/diagnostics/metrics_driftfree.json");
  MOT3D_REQUIRE_SHARED("data/kitti/label_02");
  run_rows(load_json(test::shared_path(std::string(kRef) + "/diagnostics/metrics_driftfree.json")), false);
}

TEST(ReferenceAgreement, GtSelfCheck) {
  MOT3D_REQUIRE_SHARED(std::string(kRef) + "/metrics.json");
  MOT3D_REQUIRE_SHARED("data/kitti/label_02");
  json ref;
  for (const auto& row : load_json(test::shared_path(std::string(kRef) + "/metrics.json")))
    if (row["tracker"] == "gt_selfcheck") ref = row;
  ASSERT_FALSE(ref.is_null());
  // The labels written as a result: no DontCare, score 1.0, l and w x (1 + 1e-4).
  auto data = eval::load_kitti_sequences(request(test::shared_path("data/kitti/label_02")), nullptr);
  for (auto& s : data) {
    s.results.clear();
    for (const auto& o : s.gt) {
      if (o.type == "DontCare") continue;
      auto r = o;
      r.score = 1.0;
      r.box.l *= 1 + 1e-4;
      r.box.w *= 1 + 1e-4;
      s.results.push_back(r);
    }
  }
  eval::EvalOptions o;
  o.category = category_of(ref["class"]);
  o.iou_threshold = ref["iou"];
  const auto r = eval::evaluate_class(data, o);
  compare(r, ref, true);
  EXPECT_NEAR(r.hota.assa, 1.0, 1e-12);
  EXPECT_NEAR(r.hota.deta, 1.0, 1e-12);
}
