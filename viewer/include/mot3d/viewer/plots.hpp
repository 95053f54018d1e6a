// Metric plots of evaluator reports (read with io::read_eval_json), one or more result sets
// compared: the curves the KITTI devkit draws, HOTA over alpha, per-sequence bars and the
// score distribution of true and false positives.
#pragma once

#include "mot3d/io/eval_json.hpp"
#include "mot3d/viewer/plot.hpp"

#include <string>
#include <vector>

namespace mot3d::viewer {

enum class MetricPlot {
  ClearVsRecall,  ///< "recall": sMOTA, MOTA, MOTP over the recall sweep
  HotaVsAlpha,    ///< "alpha": HOTA, DetA, AssA over the localisation threshold alpha
  PerSequence,    ///< "sequences": one bar per sequence and result set (metric: HOTA, MOTA, ...)
  ScoreHistogram  ///< "scores": true / false positives per score band of the recall sweep
};
MetricPlot metric_plot_from_string(const std::string& s);
const char* to_string(MetricPlot p);
inline constexpr MetricPlot kAllMetricPlots[] = {MetricPlot::ClearVsRecall, MetricPlot::HotaVsAlpha,
                                                 MetricPlot::PerSequence, MetricPlot::ScoreHistogram};

struct ResultSet {
  std::string label;  ///< legend text, e.g. "ours", "AB3DMOT"
  io::EvalResults results;
};

struct PlotOptions {
  std::string class_name = "car";
  std::string metric = "HOTA";  ///< PerSequence: HOTA, DetA, AssA, MOTA, MOTP or Recall
  double font_pt = 8;
  bool serif = false;
};

/// Throws std::invalid_argument when a set lacks the class or the plot needs data it lacks.
Plot make_metric_plot(MetricPlot kind, const std::vector<ResultSet>& sets, const PlotOptions& options);

}  // namespace mot3d::viewer
