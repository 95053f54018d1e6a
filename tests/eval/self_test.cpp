// Ground truth evaluated against itself gives perfect scores.
#include "eval_test_util.hpp"

#include <gtest/gtest.h>

using namespace mot3d;
using mot3d::test::kobj;

namespace {
// 50 frames: two moving cars (one truncated for a while), a van, a pedestrian pair
// crossing each other, a cyclist, and a DontCare region.
eval::SequenceData self_sequence() {
  auto s = test::make_sequence("0000", 50);
  for (int f = 0; f < 50; ++f) {
    auto a = kobj(f, 1, "Car", -5 + 0.2 * f, 15, {}, 4, 1.8, 1.5, 0.1);
    a.truncated = f < 5 ? 1 : 0;
    s.gt.push_back(a);
    s.gt.push_back(kobj(f, 2, "Car", 4, 30 - 0.3 * f, {}, 4.2, 1.7, 1.6, 1.4));
    s.gt.push_back(kobj(f, 3, "Van", 10, 25, {}, 5, 2, 2.2, 0));
    s.gt.push_back(kobj(f, 4, "Pedestrian", -2 + 0.08 * f, 10, {}, 0.9, 0.6, 1.7, 0));
    s.gt.push_back(kobj(f, 5, "Pedestrian", 2 - 0.08 * f, 10.3, {}, 0.9, 0.6, 1.7, 0));
    s.gt.push_back(kobj(f, 6, "Cyclist", 6, 12 + 0.1 * f, {}, 1.8, 0.6, 1.7, 1.57));
    auto dc = kobj(f, -1, "DontCare", -1000, -1000);
    dc.image_box = {0, 0, 50, 50};
    s.gt.push_back(dc);
  }
  for (const auto& o : s.gt)
    if (o.type != "DontCare") {
      auto r = o;
      r.score = 1.0;
      s.results.push_back(r);
    }
  return s;
}
}  // namespace

TEST(SelfEvaluation, EveryClassIsPerfect) {
  const auto data = self_sequence();
  for (Category c : {Category::Car, Category::Pedestrian, Category::Cyclist}) {
    const auto r = eval::evaluate_class({data}, test::options(c, 0.7));
    SCOPED_TRACE(to_string(c));
    EXPECT_EQ(r.best.fp, 0);
    EXPECT_EQ(r.best.fn, 0);
    EXPECT_EQ(r.best.ids, 0);
    EXPECT_EQ(r.best.frag, 0);
    EXPECT_EQ(r.best.tp, r.gt_total);  // ignored TPs (van, truncated) included
    EXPECT_DOUBLE_EQ(r.best.mota, 1.0);
    EXPECT_NEAR(r.best.motp, 1.0, 1e-9);
    EXPECT_DOUBLE_EQ(r.best.mt, 1.0);
    EXPECT_DOUBLE_EQ(r.best.ml, 0.0);
    EXPECT_NEAR(r.hota.hota, 1.0, 1e-9);
    EXPECT_NEAR(r.hota.assa, 1.0, 1e-12);
    EXPECT_NEAR(r.hota.deta, 1.0, 1e-12);
    if (c != Category::Cyclist) {  // 100 GT boxes: all 40 recall points exist
      EXPECT_EQ(r.recall_points.size(), 40u);
      EXPECT_NEAR(r.samota, 1.0, 1e-12);
      EXPECT_NEAR(r.amota, 1.0, 1e-12);
    }
  }
}
