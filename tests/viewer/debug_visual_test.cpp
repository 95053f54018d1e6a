// Visual association debugging, rendered headless (DISPLAY unset): heatmap cells coloured
// by their cost, the chosen assignment outlined, the global blocks separated, event marks
// (merge link, ID switch, false positive, miss) at known pixels, frame selection for
// --only-failures, and the debugging sheet (not blank, deterministic, errors).
// Expected colours: matplotlib's published viridis values; positions: the camera set-up.
#include "test_scenes.hpp"
#include "media_util.hpp"
#include "shared_data.hpp"
#include "tiny_trace.hpp"

#include "mot3d/io/trace_io.hpp"
#include "mot3d/scene/cost_heatmap.hpp"
#include "mot3d/viewer/debug_sheet.hpp"
#include "mot3d/scene/events.hpp"
#include "mot3d/viewer/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace mot3d::viewer {
namespace {

using test::bare_style;
using test::col_of;
using test::make_track;
using test::row_of;

// matplotlib viridis(0.0), viridis(0.5) (#21918c), viridis(1.0), 8 bits.
constexpr Rgb kViridis0{68, 1, 84};
constexpr Rgb kViridisHalf{33, 145, 140};
constexpr Rgb kViridis1{253, 231, 37};

bool near(Rgb a, Rgb b, int tol) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}
std::string str(Rgb c) {
  return "(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + ")";
}
Renderer& renderer() {
  static Renderer r(200, 200);
  return r;
}
// Whether colour c appears within `radius` pixels of (x, y).
bool found_near(const Image& img, double x, double y, Rgb c, int radius, int tol = 8) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const int px = static_cast<int>(std::floor(x)) + dx, py = static_cast<int>(std::floor(y)) + dy;
      if (px >= 0 && py >= 0 && px < img.width && py < img.height && near(img.at(px, py), c, tol)) return true;
    }
  return false;
}

// A 2 x 3 local matrix: rows tracklets 7 and 8, columns detections 0..2.
TraceMatrix local_matrix() {
  TraceMatrix m;
  m.row_labels = {TraceLabel::tracklet(7), TraceLabel::tracklet(8)};
  m.col_labels = {TraceLabel::detection(0), TraceLabel::detection(1), TraceLabel::detection(2)};
  m.entries = {{0, 0, -0.1, 0, 0.0, TraceBlock::Local}, {0, 1, -2, 0, 2.0, TraceBlock::Local}, {1, 2, -4, 0, 4.0, TraceBlock::Local}};
  m.assignment = {{0, 0}, {1, 2}};
  m.gated_out = 3;
  return m;
}

TEST(CostHeatmap, CellColourFollowsCost) {
  HeatmapStyle hs;
  hs.numbers = false;
  HeatmapLayout lay;
  const Image img = renderer().render(build_cost_heatmap(local_matrix(), false, "local", 480, 320, {}, hs, &lay));
  ASSERT_GT(lay.cell_px, 20);
  EXPECT_DOUBLE_EQ(lay.scale, 4.0);
  auto at_centre = [&](int r, int c) {
    const auto [x, y] = lay.centre(r, c);
    return img.at(static_cast<int>(x), static_cast<int>(y));
  };
  // Low cost bright: cost 0 -> viridis(1), 2 of 4 -> viridis(0.5), 4 -> viridis(0).
  EXPECT_TRUE(near(at_centre(0, 0), kViridis1, 3)) << str(at_centre(0, 0));
  EXPECT_TRUE(near(at_centre(0, 1), kViridisHalf, 3)) << str(at_centre(0, 1));
  EXPECT_TRUE(near(at_centre(1, 2), kViridis0, 3)) << str(at_centre(1, 2));
  EXPECT_EQ(at_centre(1, 0), hs.empty_cell);  // gated out
  EXPECT_EQ(at_centre(0, 2), hs.empty_cell);
}

TEST(CostHeatmap, AssignmentOutlinedOnlyOnChosenCells) {
  HeatmapStyle hs;
  hs.numbers = false;
  HeatmapLayout lay;
  const Image img = renderer().render(build_cost_heatmap(local_matrix(), false, "local", 480, 320, {}, hs, &lay));
  // The outline runs 0.14 cell inside the cell's left edge.
  auto outline_at = [&](int r, int c) {
    const auto [x, y] = lay.centre(r, c);
    return found_near(img, x - (0.5 - 0.14) * lay.cell_px, y, hs.assignment, 2, 3);
  };
  EXPECT_TRUE(outline_at(0, 0));
  EXPECT_TRUE(outline_at(1, 2));
  EXPECT_FALSE(outline_at(0, 1));  // feasible, not chosen
  EXPECT_FALSE(outline_at(1, 1));  // gated out
}

TEST(CostHeatmap, GlobalBlocksSeparated) {
  // 1 low tracklet (id 5) + 1 detection rows; 2 high (1, 2) + the low one columns.
  TraceMatrix m;
  m.row_labels = {TraceLabel::tracklet(5), TraceLabel::detection(0)};
  m.col_labels = {TraceLabel::tracklet(1), TraceLabel::tracklet(2), TraceLabel::tracklet(5)};
  m.entries = {{0, 0, -1, 0, 1.0, TraceBlock::Merge}, {0, 2, 0, 0, 2.0, TraceBlock::Terminate}, {1, 2, -0.5, 0, 0.5, TraceBlock::Extend}};
  m.assignment = {{0, 0}};
  HeatmapStyle hs;
  hs.numbers = false;
  HeatmapLayout lay;
  const Image img = renderer().render(build_cost_heatmap(m, true, "global", 480, 320, {}, hs, &lay));
  const auto [x00, y00] = lay.centre(0, 0);
  const auto [x12, y12] = lay.centre(1, 2);
  // Horizontal line between the low-tracklet row and the detection row, vertical line
  // between the high columns and the termination columns.
  EXPECT_TRUE(found_near(img, x00, y00 + 0.5 * lay.cell_px, hs.separator, 2, 3));
  EXPECT_TRUE(found_near(img, x12 - 0.5 * lay.cell_px, y12, hs.separator, 2, 3));
  EXPECT_FALSE(found_near(img, x00 + 0.5 * lay.cell_px, y00, hs.separator, 2, 3));  // between the two high columns
  // Detections x high tracklets is no block of the paper's matrix: drawn as unused.
  const auto [xu, yu] = lay.centre(1, 0);
  EXPECT_EQ(img.at(static_cast<int>(xu), static_cast<int>(yu)), hs.unused_block);
}

TEST(CostHeatmap, BigMatricesKeepTheEventRows) {
  TraceMatrix m;
  for (int i = 0; i < 30; ++i) m.row_labels.push_back(TraceLabel::tracklet(100 + i));
  m.col_labels = {TraceLabel::detection(0)};
  m.entries = {{25, 0, -1, 0, 1.0, TraceBlock::Local}};
  HeatmapStyle hs;
  hs.max_rows = 10;
  HeatmapLayout lay;
  build_cost_heatmap(m, false, "local", 480, 320, {TraceLabel::tracklet(125)}, hs, &lay);
  ASSERT_EQ(lay.rows.size(), 10u);
  EXPECT_NE(std::find(lay.rows.begin(), lay.rows.end(), 25), lay.rows.end());
  EXPECT_TRUE(std::is_sorted(lay.rows.begin(), lay.rows.end()));
}

FrameDrawing bev(const FrameInput& in) {
  const Style s = bare_style();
  TrailBook trails(0);
  return build_frame(in, trails, in.ego, 0.0, s, 200, 200);
}

TEST(EventMarks, MergeLinkDrawnBetweenOldAndNewTracklet) {
  // Track 3 (new, high) at x = +5 m; the old tracklet 9 was merged away: only the trace has it, at x = -5 m.
  io::TracedFrame tf;
  tf.sequence = "0000";
  tf.trace.frame = 4;
  TraceTracklet old_t, new_t;
  old_t.id = 9, old_t.high = false, old_t.predicted_box = {-5, 0, 0.75, 4, 2, 1.5, 0};
  new_t.id = 3, new_t.high = true, new_t.predicted_box = {5, 0, 0.75, 4, 2, 1.5, 0};
  tf.trace.tracklets = {new_t, old_t};
  TraceDecision dec;
  dec.event = TraceEvent::Merge;
  dec.track_id = 3;  // kept
  dec.other_id = 9;
  tf.trace.decisions = {dec};
  const EventMarks marks = marks_from_trace({tf}, "0000", false);
  ASSERT_EQ(marks.size(), 1u);
  const auto& m = marks.at(4).at(0);
  EXPECT_EQ(m.kind, MarkKind::Merge);
  ASSERT_EQ(m.track_ids, (std::vector<std::int64_t>{9, 3}));  // old (low) first

  FrameInput in;
  in.frame = 4;
  in.tracks = {make_track(3, 5, 0, 4, 2, 0.9, true)};
  FrameDrawing d = bev(in);
  EXPECT_EQ(draw_event_marks(d, in, marks.at(4), 0.0), 1);
  const Image img = renderer().render(d);
  const Rgb merge = EventStyle{}.merge;
  // On the link: the midpoint (0, 0) and a quarter of the way (x = -2.5 m).
  EXPECT_TRUE(found_near(img, col_of(0), row_of(0), merge, 1)) << str(img.at(100, 100));
  EXPECT_TRUE(found_near(img, col_of(0), row_of(-2.5), merge, 1));
  // Off the link: 3 m to the side.
  EXPECT_FALSE(found_near(img, col_of(3), row_of(0), merge, 2));
  EXPECT_EQ(img.at(static_cast<int>(col_of(-3)), static_cast<int>(row_of(0))), bare_style().background);
}

TEST(EventMarks, IdentityErrorsFalsePositivesAndMissesInTheirOwnStyles) {
  FrameInput in;
  in.frame = 2;
  in.tracks = {make_track(1, 5, 5, 4, 2, 0.9, true), make_track(2, -5, -5, 4, 2, 0.9, true)};
  in.ground_truth = {{7, "Car", {-5, 5, 0.75, 4, 2, 1.5, 0}}};
  // Failures reach the viewer as plain data (the CLI converts debug::FailureReport).
  const std::vector<FailureMark> failures = {{"0000", 2, FailureKind::IdSwitch, {1}, 4},
                                             {"0000", 2, FailureKind::FalsePositive, {2}, -1},
                                             {"0000", 2, FailureKind::Miss, {}, 7},
                                             {"0001", 2, FailureKind::Miss, {}, 7}};  // other sequence
  EventMarks marks;
  add_failure_marks(marks, failures, "0000");
  ASSERT_EQ(marks.at(2).size(), 3u);
  FrameDrawing d = bev(in);
  EXPECT_EQ(draw_event_marks(d, in, marks.at(2), 0.0), 3);
  const Image img = renderer().render(d);
  const EventStyle es;
  // ID switch: outline 0.6 m outside the box of track 1 (front edge at x = 5 + 2 + 0.6).
  EXPECT_TRUE(found_near(img, col_of(5), row_of(7.6), es.id_switch, 2));
  // False positive: a cross through the centre of track 2.
  EXPECT_TRUE(found_near(img, col_of(-5), row_of(-5), es.false_positive, 1));
  // Miss: the ground-truth box's halo, dashed, in the miss colour (some pixel of its front edge).
  bool miss = false;
  for (double y = 3.0; y <= 7.0; y += 0.2) miss = miss || found_near(img, col_of(y), row_of(-2.4), es.miss, 1);
  EXPECT_TRUE(miss);
  // No mark colour elsewhere, e.g. at the origin.
  EXPECT_EQ(img.at(100, 100), bare_style().background);
}

TEST(EventMarks, MarksWithoutKnownBoxesAreSkipped) {
  EventMark m;
  m.kind = MarkKind::IdSwitch;
  m.track_ids = {42};
  m.trace_boxes = {std::nullopt};
  FrameInput in;
  FrameDrawing d = bev(in);
  const auto layers = d.scene.layers.size();
  EXPECT_EQ(draw_event_marks(d, in, {m}, 0.0), 0);
  EXPECT_EQ(d.scene.layers.size(), layers);
}

TEST(EventMarks, OnlyFailureFramesWithContext) {
  EventMarks marks;
  marks[10].push_back({MarkKind::IdSwitch, {1}, -1, {}, ""});
  marks[12].push_back({MarkKind::Merge, {1, 2}, -1, {}, ""});
  marks[30].push_back({MarkKind::Birth, {5}, -1, {}, ""});
  EXPECT_EQ(frames_with_context(marks, {MarkKind::IdSwitch, MarkKind::Merge}, 2, 0, 13),
            (std::set<std::int64_t>{8, 9, 10, 11, 12, 13}));
  EXPECT_EQ(frames_with_context(marks, {MarkKind::Birth}, 1, 0, 100), (std::set<std::int64_t>{29, 30, 31}));
  EXPECT_TRUE(frames_with_context(marks, {MarkKind::Miss}, 3, 0, 100).empty());
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(DebugSheet, NotBlankAndDeterministic) {
  const std::string dir = test::temp_dir("debug_sheet");
  DebugSheetRequest rq;
  rq.trace = test::write_tiny_trace(dir + "/trace");
  rq.sequence = "0000";
  rq.frame = 1;
  rq.width = 960;
  rq.height = 540;
  rq.output_dir = dir + "/a";
  const std::string a = render_debug_sheet(rq);
  EXPECT_EQ(fs::path(a).filename().string(), "sheet_0000_000001.png");
  rq.output_dir = dir + "/b";
  const std::string b = render_debug_sheet(rq);
  const std::string bytes = read_all(a);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes, read_all(b));
  const std::string rgb = test::decode_png_rgb(a);
  ASSERT_EQ(rgb.size(), 960u * 540u * 3u);
  std::set<int> colours;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3 * 7)
    colours.insert((static_cast<unsigned char>(rgb[i]) << 16) | (static_cast<unsigned char>(rgb[i + 1]) << 8) |
                   static_cast<unsigned char>(rgb[i + 2]));
  EXPECT_GT(colours.size(), 20u);  // panels, heatmap colours, text: far from blank
  // The local heatmap's chosen cell (cost 0.21 of 5.1: near viridis(1)) is somewhere in the bottom-left panel.
  bool bright = false;
  for (int y = 270; y < 540 && !bright; ++y)
    for (int x = 0; x < 960 * 28 / 100 && !bright; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * 960 + x) * 3;
      bright = near({static_cast<std::uint8_t>(rgb[i]), static_cast<std::uint8_t>(rgb[i + 1]),
                     static_cast<std::uint8_t>(rgb[i + 2])},
                    Colormap::get("viridis").at(1.0 - 0.21 / 5.1), 2);
    }
  EXPECT_TRUE(bright);
}

TEST(DebugSheet, MissingFrameThrowsAndWritesNothing) {
  const std::string dir = test::temp_dir("debug_sheet_err");
  DebugSheetRequest rq;
  rq.trace = test::write_tiny_trace(dir + "/trace");
  rq.sequence = "0000";
  rq.frame = 7;
  rq.output_dir = dir + "/out";
  EXPECT_THROW(render_debug_sheet(rq), std::runtime_error);
  EXPECT_FALSE(fs::exists(rq.output_dir));
  rq.frame = 1;
  rq.trace = dir + "/missing.trace.jsonl";
  EXPECT_ANY_THROW(render_debug_sheet(rq));
  EXPECT_FALSE(fs::exists(rq.output_dir));
}

}  // namespace
}  // namespace mot3d::viewer
