// Plot data built from eval reports (pure C++; drawing is tested in vector_export_test).
#include "mot3d/viewer/plots.hpp"

#include <gtest/gtest.h>

#include <utility>

namespace mot3d::viewer {
namespace {

io::EvalResults report(const std::string& path, double shift) {
  io::EvalResults r;
  r.path = path;
  io::EvalClass c;
  c.name = "car";
  // Cumulative counts over score thresholds 0.1, 0.5, 0.9 (boxes with score >= threshold).
  c.recall_points = {{0.1, 0.3, 0.3, 0.5 + shift, 0.4, 0.7, 100, 40},
                     {0.5, 0.6, 0.6, 0.6 + shift, 0.5, 0.72, 80, 10},
                     {0.9, 0.9, 0.9, 0.4 + shift, 0.3, 0.75, 30, 1}};
  c.alpha = {0.05, 0.5, 0.95};
  c.hota_alpha = {0.9, 0.6, 0.1};
  c.deta_alpha = {0.9, 0.7, 0.2};
  c.assa_alpha = {0.9, 0.5, 0.05};
  c.sequences = {{"0000", 0.5, 0.7, 0.6, 0.6 + shift, 0.7, 0.5, 1}, {"0003", 0.4, 0.7, 0.6, 0.3, 0.4, 0.2, 0}};
  r.classes.push_back(c);
  return r;
}

TEST(MetricPlots, CurvesOverRecallHaveThreeMetricsPerSetAndDashesForTheSecond) {
  const std::vector<ResultSet> sets{{"ours", report("a.json", 0)}, {"base", report("b.json", -0.1)}};
  const Plot p = make_metric_plot(MetricPlot::ClearVsRecall, sets, {});
  ASSERT_EQ(p.series.size(), 6u);
  EXPECT_EQ(p.series[0].name, "sMOTA (ours)");
  EXPECT_FALSE(p.series[0].dashed);
  EXPECT_TRUE(p.series[3].dashed);
  EXPECT_EQ(p.series[0].color, p.series[3].color) << "same metric, same colour";
  EXPECT_DOUBLE_EQ(p.series[3].y[1], 0.5);
  EXPECT_EQ(p.x_label, "recall (fraction)");
}

TEST(MetricPlots, PerSequenceBarsFollowTheFirstSetsSequences) {
  const std::vector<ResultSet> sets{{"ours", report("a.json", 0)}, {"base", report("b.json", -0.1)}};
  PlotOptions o;
  o.metric = "HOTA";
  const Plot p = make_metric_plot(MetricPlot::PerSequence, sets, o);
  EXPECT_EQ(p.kind, Plot::Kind::Bars);
  EXPECT_EQ(p.x_categories, (std::vector<std::string>{"0000", "0003"}));
  ASSERT_EQ(p.series.size(), 2u);
  EXPECT_DOUBLE_EQ(p.series[1].y[0], 0.5);
  EXPECT_NE(p.series[0].color, p.series[1].color);
  o.metric = "speed";
  EXPECT_THROW(make_metric_plot(MetricPlot::PerSequence, sets, o), std::invalid_argument);
}

TEST(MetricPlots, ScoreHistogramIsTheDifferenceOfCumulativeCounts) {
  const Plot p = make_metric_plot(MetricPlot::ScoreHistogram, {{"ours", report("a.json", 0)}}, {});
  ASSERT_EQ(p.series.size(), 2u);
  EXPECT_EQ(p.series[0].y, (std::vector<double>{20, 50, 30})) << "TP in [0.1,0.5), [0.5,0.9), [0.9,inf)";
  EXPECT_EQ(p.series[1].y, (std::vector<double>{30, 9, 1}));
  EXPECT_EQ(p.x_categories, (std::vector<std::string>{"0.10", "0.50", "0.90"}));
}

TEST(MetricPlots, MissingClassNamesTheFile) {
  PlotOptions o;
  o.class_name = "cyclist";
  try {
    make_metric_plot(MetricPlot::HotaVsAlpha, {{"ours", report("a.json", 0)}}, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("a.json: no class 'cyclist'"), std::string::npos) << e.what();
  }
}

// Side-by-side sets drawn on one axis must be of the same length: a second report with one
// sequence more or another alpha grid is an error naming both sets (recall sweeps may differ).
TEST(MetricPlots, SideBySideSetsOfDifferentLengthsAreRefused) {
  auto error = [](MetricPlot kind, const io::EvalResults& other) {
    PlotOptions o;
    try {
      make_metric_plot(kind, {{"ours", report("a.json", 0)}, {"base", other}}, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  io::EvalResults more = report("b.json", 0);
  more.classes[0].sequences.push_back({"0005", 0.4, 0.7, 0.6, 0.3, 0.4, 0.2, 0});
  EXPECT_EQ(error(MetricPlot::PerSequence, more),
            "result sets 'ours' (a.json) and 'base' (b.json) differ in length: 2 and 3 sequences; side-by-side sets must "
            "come from the same evaluation settings");
  io::EvalResults other = report("b.json", 0);
  other.classes[0].sequences[1].name = "0004";
  EXPECT_EQ(error(MetricPlot::PerSequence, other),
            "result sets 'ours' and 'base' hold different sequences: b.json has no sequence '0003'");
  io::EvalResults shorter = report("b.json", 0);
  shorter.classes[0].recall_points.pop_back();
  EXPECT_EQ(error(MetricPlot::ClearVsRecall, shorter), "no error") << "a sweep stops at the recall reached";
  shorter.classes[0].alpha.pop_back();
  shorter.classes[0].hota_alpha.pop_back();
  shorter.classes[0].deta_alpha.pop_back();
  shorter.classes[0].assa_alpha.pop_back();
  EXPECT_NE(error(MetricPlot::HotaVsAlpha, shorter).find("differ in length: 3 and 2 alpha values"), std::string::npos);
  io::EvalResults no_car = report("b.json", 0);
  no_car.classes[0].name = "pedestrian";
  EXPECT_EQ(error(MetricPlot::HotaVsAlpha, no_car), "b.json: no class 'car' in the report (it has 'pedestrian')");
}

TEST(MetricPlots, PaletteIsOkabeIto) {
  EXPECT_EQ(palette_color(0), (Rgb{0, 114, 178}));
  EXPECT_EQ(palette_color(1), (Rgb{230, 159, 0}));
  EXPECT_EQ(palette_color(8), palette_color(0));
}

TEST(MetricPlots, LegendGoesWhereItHidesTheLeastData) {
  // HOTA over alpha as in the results figure: level near the top, then falling at the right;
  // a second curve level at 0.5. Top right and top left hold curve, bottom left is free.
  Plot p;
  p.y_range = std::make_pair(0.0, 1.0);
  PlotSeries high{"HOTA", {}, {}, palette_color(0), false}, mid{"DetA", {}, {}, palette_color(1), false};
  for (int i = 0; i <= 19; ++i) {
    const double a = 0.05 * (i + 1);
    high.x.push_back(a), high.y.push_back(a < 0.6 ? 0.9 : 0.9 - 2.2 * (a - 0.6));
    mid.x.push_back(a), mid.y.push_back(0.5);
  }
  p.series = {high, mid};
  EXPECT_EQ(legend_corner(p, 0.4, 0.3), LegendCorner::BottomLeft);
  // A curve along the bottom only: the usual top right.
  Plot low;
  low.series = {{"MOTA", {0, 0.5, 1}, {0.0, 0.1, 0.05}, palette_color(0), false}};
  low.y_range = std::make_pair(0.0, 1.0);
  EXPECT_EQ(legend_corner(low, 0.4, 0.3), LegendCorner::TopRight);
  // Bars fill from 0 up: tall bars on the left leave the top right free.
  Plot bars;
  bars.kind = Plot::Kind::Bars;
  bars.x_categories = {"0000", "0001", "0002"};
  bars.series = {{"ours", {0, 1, 2}, {0.9, 0.5, 0.1}, palette_color(0), false}};
  EXPECT_EQ(legend_corner(bars, 0.35, 0.3), LegendCorner::TopRight);
  bars.series[0].y = {0.1, 0.5, 0.9};
  EXPECT_EQ(legend_corner(bars, 0.35, 0.3), LegendCorner::TopLeft);
  EXPECT_EQ(legend_corner(Plot{}, 0.4, 0.3), LegendCorner::TopRight);  // no data
  // A third curve level at 0.2 fills the bottom left too: every corner holds data (as in the
  // results figure's panel b), so the legend goes beside the plot instead of over a curve.
  Plot full = p;
  full.series.push_back({"AssA", high.x, std::vector<double>(high.x.size(), 0.2), palette_color(2), false});
  EXPECT_EQ(legend_corner(full, 0.4, 0.3), LegendCorner::Outside);
  EXPECT_EQ(legend_corner(full, 0.4, 0.15), LegendCorner::BottomLeft) << "a shorter box fits under 0.2";
}

}  // namespace
}  // namespace mot3d::viewer
