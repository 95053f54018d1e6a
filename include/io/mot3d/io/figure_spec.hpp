// `mot3d figure SPEC.yaml`: a multi-panel figure described in YAML (examples/figures/).
// Every key except `panels` is optional; unknown keys are errors with file and line.
//
//   page: {width: 17.8cm, height: 9cm, dpi: 300, font_pt: 8, serif: false,
//          columns: 3, letters: true, legend: true}    # lengths: cm, mm or in
//   datasets:                                           # paths relative to the spec file
//     sim: {points: DIR, tracks: DIR, detections: DIR, gt: DIR, calib: DIR, poses: DIR,
//           sequence: "0000", style: FILE.yaml}
//   panels:
//     - {frame: 12, dataset: sim, view: bev | chase, title: "t = 1.2 s", span: 1,
//        layers: [points, tracks, labels, ellipses, trails, detections, ground_truth, grid, ego],
//        camera: {half_height_m, ahead_m, behind_m, above_m, look_ahead_m, view_angle_deg}}
//     - {plot: recall | alpha | sequences | scores, class: car, metric: HOTA,
//        results: [{label: ours, file: a.json}, {label: baseline, file: b.json}]}
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mot3d::io {

struct FigureDataset {
  std::string points, tracks, detections, ground_truth, calib, poses, sequence, style;
};

struct FigureCamera {
  std::optional<double> half_height_m, ahead_m;                                  ///< bird's-eye view
  std::optional<double> behind_m, above_m, look_ahead_m, view_angle_deg;        ///< chase view
};

struct FigureResults {
  std::string label, file;
};

struct FigurePanel {
  enum class Kind { Frame, Plot };
  Kind kind = Kind::Frame;
  std::string title;
  int span = 1;  ///< grid columns it covers
  // Frame panels.
  std::string dataset;
  std::int64_t frame = 0;
  std::string view = "bev";
  FigureCamera camera;
  std::optional<std::vector<std::string>> layers;  ///< unset: the style's
  // Plot panels.
  std::string plot;
  std::string class_name = "car", metric = "HOTA";
  std::vector<FigureResults> results;
};

struct FigureSpec {
  std::string path;
  double width_in = 7.0, height_in = 3.5;  ///< page size, inches
  double dpi = 300;                        ///< pixels per inch of the raster parts and the PNG
  double font_pt = 8;
  bool serif = false;
  int columns = 2;
  bool letters = true, legend = true;
  std::map<std::string, FigureDataset> datasets;
  std::vector<FigurePanel> panels;
};

/// The layer names `layers:` accepts.
const std::vector<std::string>& figure_layer_names();

/// Reads and checks a spec (datasets referenced exist, spans fit the columns, page at most
/// 16384 pixels a side); relative paths are resolved against the spec's folder.
FigureSpec read_figure_spec(const std::string& path);

}  // namespace mot3d::io
