// Style files: defaults, every kind of bad value named by file, line and key, and the
// example file documenting exactly the defaults.
#include "mot3d/io/errors.hpp"
#include "mot3d/scene/style.hpp"

#include <gtest/gtest.h>

namespace mot3d::viewer {
namespace {

void expect_error(const std::string& yaml, std::size_t line, const std::string& fragment) {
  try {
    parse_style(yaml, "s.yaml");
    FAIL() << "expected an error for:\n" << yaml;
  } catch (const io::ParseError& e) {
    EXPECT_EQ(e.path(), "s.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Style, EmptyFileKeepsDefaults) {
  const Style s = parse_style("", "empty.yaml");
  EXPECT_EQ(s.view, ViewMode::Both);
  EXPECT_EQ(s.points.colormap, "greys") << "points in a map that no track colouring uses";
  EXPECT_FALSE(s.ground_z_m.has_value());
  EXPECT_EQ(s.prediction.sigmas, (std::vector<double>{1, 2, 3}));
}

TEST(Style, ReadsNestedValues) {
  const Style s = parse_style(
      "view: bev\nbackground: [1, 2, 3]\nground_z_m: -1.7\npoints:\n  color_by: intensity\n  size_px: 3\n"
      "tracks:\n  color_by: id\n  labels: all\nprediction:\n  sigmas: [2]\nencode:\n  png_compression: 6\n",
      "s.yaml");
  EXPECT_EQ(s.view, ViewMode::Bev);
  EXPECT_EQ(s.background, (Rgb{1, 2, 3}));
  EXPECT_DOUBLE_EQ(*s.ground_z_m, -1.7);
  EXPECT_EQ(s.points.color_by, PointColoring::Intensity);
  EXPECT_FLOAT_EQ(s.points.size_px, 3.0f);
  EXPECT_EQ(s.tracks.color_by, TrackColoring::Id);
  EXPECT_EQ(s.tracks.labels, LabelSelection::All);
  EXPECT_EQ(s.prediction.sigmas, (std::vector<double>{2}));
  EXPECT_EQ(s.encode.png_compression, 6);
}

TEST(Style, ErrorsNameLineAndKey) {
  expect_error("points:\n  colr_by: height\n", 2, "unknown key 'points.colr_by'");
  expect_error("view: sideways\n", 1, "'sideways' is not one of");
  expect_error("points:\n  size_px: big\n", 2, "points.size_px': expected a number");
  expect_error("points:\n  size_px: -2\n", 2, "out of range");
  expect_error("background: [1, 2]\n", 1, "expected [r, g, b]");
  expect_error("background: [1, 2, 300]\n", 1, "out of range");
  expect_error("tracks:\n  colormap: jet\n", 2, "unknown colormap 'jet'");
  expect_error("grid: 5\n", 1, "expected a mapping");
  expect_error("prediction:\n  sigmas: [1, .nan]\n", 2, "expected a number");
  expect_error("view: [bev\n", 2, "YAML syntax error");
  expect_error("points:\n  height_min_m: 3\n  height_max_m: 1\n", 0, "height_max_m must be greater");
}

TEST(Style, MissingFile) {
  EXPECT_THROW(load_style("/nonexistent/style.yaml"), io::ParseError);
}

TEST(Style, ExampleFileListsTheDefaults) {
  const Style d;
  const Style e = load_style(std::string(MOT3D_SOURCE_DIR) + "/examples/style/default.yaml");
  EXPECT_EQ(e.view, d.view);
  EXPECT_EQ(e.background, d.background);
  EXPECT_EQ(e.ground_z_m.has_value(), d.ground_z_m.has_value());
  EXPECT_FLOAT_EQ(e.points.size_px, d.points.size_px);
  EXPECT_DOUBLE_EQ(e.points.height_max_m, d.points.height_max_m);
  EXPECT_DOUBLE_EQ(e.points.tint_strength, d.points.tint_strength);
  EXPECT_FLOAT_EQ(e.tracks.line_width_px, d.tracks.line_width_px);
  EXPECT_DOUBLE_EQ(e.tracks.low_dash_m, d.tracks.low_dash_m);
  EXPECT_EQ(e.tracks.labels, d.tracks.labels);
  EXPECT_EQ(e.tracks.trail_frames, d.tracks.trail_frames);
  EXPECT_EQ(e.prediction.sigmas, d.prediction.sigmas);
  EXPECT_EQ(e.detections.color, d.detections.color);
  EXPECT_EQ(e.ground_truth.color, d.ground_truth.color);
  EXPECT_DOUBLE_EQ(e.grid.ring_max_m, d.grid.ring_max_m);
  EXPECT_DOUBLE_EQ(e.ego.offset_x_m, d.ego.offset_x_m);
  EXPECT_DOUBLE_EQ(e.bev.half_height_m, d.bev.half_height_m);
  EXPECT_DOUBLE_EQ(e.chase.above_m, d.chase.above_m);
  EXPECT_DOUBLE_EQ(e.camera.smoothing_s, d.camera.smoothing_s);
  EXPECT_EQ(e.hud.font_px, d.hud.font_px);
  EXPECT_EQ(e.encode.png_compression, d.encode.png_compression);
  EXPECT_EQ(e.encode.video_preset, d.encode.video_preset);
}

}  // namespace
}  // namespace mot3d::viewer
