// The label layout, without VTK: in crowded frames at every size, from a 4K still to a
// 4-panel paper figure, no two labels overlap and none covers the HUD, the legend, the
// colour bar or its view's edge; labels keep their place from frame to frame.
#include "dense_scene.hpp"

#include "mot3d/scene/label_layout.hpp"
#include "mot3d/scene/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mot3d::viewer {
namespace {

struct Size {
  int width, height;
  std::optional<double> dpi;
  const char* name;
};

// Every text of the laid-out drawing, per view, against every other and the view's edge.
void expect_no_overlap(const FrameDrawing& d, const std::string& what, double min_gap_px = 0) {
  for (std::size_t v = 0; v < d.views.size(); ++v) {
    const double vw = d.width * (d.views[v].viewport.x1 - d.views[v].viewport.x0);
    const double vh = d.height * (d.views[v].viewport.y1 - d.views[v].viewport.y0);
    const std::vector<PixelRect> r = hud_rects(d, v, vw, vh);
    for (std::size_t i = 0; i < r.size(); ++i) {
      EXPECT_TRUE(r[i].inside({0, 0, vw, vh})) << what << " view " << v << ": text " << i << " [" << r[i].x0 << ", "
                                               << r[i].y0 << ", " << r[i].x1 << ", " << r[i].y1 << "] leaves the view";
      for (std::size_t j = i + 1; j < r.size(); ++j) {
        EXPECT_FALSE(r[i].intersects(r[j])) << what << " view " << v << ": texts " << i << " and " << j << " overlap";
        // On the same line, a word space at least: else "0.63" and "2 Car" read as "0.632 Car".
        const bool same_line = r[i].y0 < r[j].y1 && r[j].y0 < r[i].y1;
        const double gap = std::max(r[j].x0 - r[i].x1, r[i].x0 - r[j].x1);
        if (same_line) {
          EXPECT_GE(gap, min_gap_px) << what << " view " << v << ": texts " << i << " and " << j << " touch";
        }
      }
    }
  }
}

// The pixel rectangle that HUD text `t` of `d` covers in its view.
PixelRect rect_of(FrameDrawing d, const HudText& t) {
  const View& v = d.views[t.view];
  d.hud = {t};
  d.color_bar.reset();
  d.hidden_count_hud.reset();
  return hud_rects(d, t.view, d.width * (v.viewport.x1 - v.viewport.x0), d.height * (v.viewport.y1 - v.viewport.y0))
      .front();
}

// Labels (the HUD entries from `hud_before` on, once laid out) keep a font size across and
// half a font size above or below from the HUD, the legend and the colour bar: closer, a
// label beside a legend line reads as part of it.
void expect_clear_of_hud(FrameDrawing d, std::size_t hud_before, const std::string& what) {
  std::vector<HudText> labels(d.hud.begin() + static_cast<std::ptrdiff_t>(hud_before), d.hud.end());
  d.hud.resize(hud_before);
  for (std::size_t v = 0; v < d.views.size(); ++v) {
    const double vw = d.width * (d.views[v].viewport.x1 - d.views[v].viewport.x0);
    const double vh = d.height * (d.views[v].viewport.y1 - d.views[v].viewport.y0);
    const std::vector<PixelRect> hud = hud_rects(d, v, vw, vh);
    for (const HudText& l : labels) {
      if (l.view != v) continue;
      const PixelRect r = rect_of(d, l);
      const double hx = 1.0 * l.font_px - 1e-6, hy = 0.5 * l.font_px - 1e-6;
      for (const PixelRect& h : hud)
        EXPECT_FALSE(h.intersects({r.x0 - hx, r.y0 - hy, r.x1 + hx, r.y1 + hy}))
            << what << " view " << v << ": label '" << l.text << "' crowds the HUD at [" << h.x0 << ", " << h.y0 << ", "
            << h.x1 << ", " << h.y1 << "]";
    }
  }
}

TEST(LabelLayout, DenseFramesAtEverySizeHaveNoOverlap) {
  const FrameInput in = test::dense_frame(160);
  const Size sizes[] = {{3840, 2160, std::nullopt, "4K"},
                        {1280, 720, std::nullopt, "720p"},
                        {640, 360, std::nullopt, "small"},
                        // One panel of a 4-panel figure 17.8 x 5.4 cm at 300 dpi, labels at 7 pt
                        // as `mot3d figure` makes them (figure.cpp: panel_style).
                        {486, 560, 300.0 * 7 / 13, "paper panel"}};
  for (const Size& s : sizes)
    for (ViewMode mode : {ViewMode::Both, ViewMode::Bev, ViewMode::Chase}) {
      Style style = test::dense_style();
      style.view = mode;
      style.dpi = s.dpi;
      style.tracks.label_short = s.dpi.has_value();
      TrailBook trails(style.tracks.trail_frames);
      trails.update(in, style);
      FrameDrawing d = build_frame(in, trails, in.ego, -1.65, style, s.width, s.height);
      if (s.dpi) d.hud.clear(), d.hidden_count_hud.reset(), d.color_bar.reset();  // a figure panel (figure.cpp)
      ASSERT_FALSE(d.scene.labels.empty());
      int smallest_font = 1000;
      for (const Label& l : d.scene.labels) smallest_font = std::min(smallest_font, l.font_px);
      const std::size_t hud_before = d.hud.size();
      const LayoutStats st = LabelLayout().layout(d);
      const std::string what = std::string(s.name) + "/" + name_in(view_mode_names(), mode);
      EXPECT_TRUE(d.scene.labels.empty()) << what << ": every label placed or dropped";
      EXPECT_GE(st.placed, 8) << what;
      expect_no_overlap(d, what, 0.3 * smallest_font - 1e-9);
      expect_clear_of_hud(d, hud_before, what);
      if (st.hidden > 0 && !s.dpi) {
        EXPECT_NE(d.hud.front().text.find(std::to_string(st.hidden) + " label"), std::string::npos)
            << what << ": the HUD says how many are hidden: " << d.hud.front().text;
      }
    }
}

// Without a layout the renderer would draw every label at its anchor: the dense frame's
// labels do overlap there (the test above would fail without LabelLayout).
TEST(LabelLayout, TheDenseFrameDoesCrowdItsAnchors) {
  const FrameInput in = test::dense_frame(160);
  Style style = test::dense_style();
  style.view = ViewMode::Bev;
  TrailBook trails(0);
  FrameDrawing d = build_frame(in, trails, in.ego, -1.65, style, 1280, 720);
  std::vector<PixelRect> at;
  int overlaps = 0;
  for (const Label& l : d.scene.labels) {
    const auto p = project_to_view(d.views[0].camera, l.position, 1280, 720);
    ASSERT_TRUE(p);
    const auto [w, h] = text_extent_px(l.text, l.font_px);
    const PixelRect r{p->x() - 0.5 * w, p->y() - h, p->x() + 0.5 * w, p->y()};
    for (const auto& o : at) overlaps += r.intersects(o);
    at.push_back(r);
  }
  EXPECT_GT(overlaps, 20);
}

// Labels with no room beside their box are moved out and tied to it by a leader line; the
// line runs through no text (sampled along its length, independently of the layout's own
// clipping), starts on the edge of a placed label and is drawn in its own view only.
TEST(LabelLayout, MovedLabelsHaveLeadersThatCrossNoText) {
  const FrameInput in = test::dense_frame(160);
  for (ViewMode mode : {ViewMode::Bev, ViewMode::Both}) {
    Style style = test::dense_style();
    style.view = mode;
    TrailBook trails(0);
    FrameDrawing d = build_frame(in, trails, in.ego, -1.65, style, 1280, 720);
    const LayoutStats st = LabelLayout().layout(d);
    const std::string what = name_in(view_mode_names(), mode);
    ASSERT_GT(st.led, 0) << what << ": the dense frame has labels that cannot sit beside their box";
    std::size_t segments = 0;
    for (std::size_t v = 0; v < d.views.size(); ++v) {
      const View& view = d.views[v];
      const double vw = d.width * (view.viewport.x1 - view.viewport.x0);
      const double vh = d.height * (view.viewport.y1 - view.viewport.y0);
      const std::vector<PixelRect> texts = hud_rects(d, v, vw, vh);
      const Layer& lines = view.leader_lines;
      EXPECT_EQ(lines.kind, Layer::Kind::Lines);
      segments += lines.vertex_count() / 2;
      for (std::size_t s = 0; s + 1 < lines.vertex_count(); s += 2) {
        const auto pa = project_to_view(view.camera, {lines.xyz[3 * s], lines.xyz[3 * s + 1], lines.xyz[3 * s + 2]}, vw, vh);
        const auto pb =
            project_to_view(view.camera, {lines.xyz[3 * s + 3], lines.xyz[3 * s + 4], lines.xyz[3 * s + 5]}, vw, vh);
        ASSERT_TRUE(pa && pb);
        EXPECT_GE((*pb - *pa).norm(), 3.0) << what << ": a leader too short to see";
        bool starts_on_a_label = false;
        for (const PixelRect& r : texts)
          starts_on_a_label |= pa->x() >= r.x0 - 0.5 && pa->x() <= r.x1 + 0.5 && pa->y() >= r.y0 - 0.5 && pa->y() <= r.y1 + 0.5;
        EXPECT_TRUE(starts_on_a_label) << what << " view " << v << ": leader " << s / 2 << " starts on no label";
        for (int k = 1; k < 50; ++k) {
          const Eigen::Vector2d p = *pa + (*pb - *pa) * (k / 50.0);
          for (const PixelRect& r : texts)
            EXPECT_FALSE(p.x() > r.x0 + 0.5 && p.x() < r.x1 - 0.5 && p.y() > r.y0 + 0.5 && p.y() < r.y1 - 0.5)
                << what << " view " << v << ": leader " << s / 2 << " runs through a text";
        }
      }
    }
    EXPECT_EQ(segments, static_cast<std::size_t>(st.led)) << what;
  }
}

TEST(LabelLayout, UnprojectInvertsProjectInBothCameras) {
  Camera bev;  // orthographic, looking down
  Camera chase;
  chase.orthographic = false;
  chase.position = {-12, 0, 6};
  chase.focal_point = {10, 0, 0};
  chase.view_up = {0, 0, 1};
  for (const Camera& c : {bev, chase})
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(5, 3, 0.5), Eigen::Vector3d(20, -7, 1.2)}) {
      const auto px = project_to_view(c, p, 800, 450);
      ASSERT_TRUE(px);
      const double depth = (p - c.position).dot((c.focal_point - c.position).normalized());
      EXPECT_LT((unproject_from_view(c, *px, depth, 800, 450) - p).norm(), 1e-9);
    }
}

TEST(LabelLayout, HighConfidenceLabelsGoFirstWhenThereIsNoRoom) {
  const FrameInput in = test::dense_frame(160);
  Style style = test::dense_style();
  style.view = ViewMode::Bev;
  TrailBook trails(0);
  FrameDrawing d = build_frame(in, trails, in.ego, -1.65, style, 640, 360);
  const LayoutStats st = LabelLayout().layout(d);
  ASSERT_GT(st.hidden, 0) << "a 640x360 view cannot hold 160 labels";
  int high_placed = 0, low_placed = 0;
  for (const HudText& h : d.hud)
    for (const TrackReport& t : in.tracks)
      if (h.text.rfind(std::to_string(t.id) + " ", 0) == 0) (t.high_confidence ? high_placed : low_placed)++;
  EXPECT_GT(high_placed, low_placed);
}

TEST(LabelLayout, LabelsKeepTheirPlaceFromFrameToFrame) {
  FrameInput in = test::dense_frame(40);
  Style style = test::dense_style();
  style.view = ViewMode::Bev;
  TrailBook trails(0);
  LabelLayout layout;
  auto places = [&](const FrameInput& f) {
    FrameDrawing d = build_frame(f, trails, f.ego, -1.65, style, 1280, 720);
    layout.layout(d);
    std::map<std::string, std::pair<double, double>> out;  // label text -> offset from its track
    for (const HudText& h : d.hud)
      for (const TrackReport& t : f.tracks)
        if (h.text.rfind(std::to_string(t.id) + " ", 0) == 0) {
          const auto c = project_to_view(d.views[0].camera, {t.box.x, t.box.y, t.box.z}, 1280, 720);
          out[std::to_string(t.id)] = {h.x * 1280 - c->x(), h.y * 720 - c->y()};
        }
    return out;
  };
  const auto a = places(in);
  for (auto& t : in.tracks) t.box.x += 0.2;  // everything moves a little
  in.frame += 1;
  const auto b = places(in);
  int kept = 0;
  for (const auto& [id, off] : a)
    if (b.count(id) && std::abs(b.at(id).first - off.first) < 1.5 && std::abs(b.at(id).second - off.second) < 1.5) ++kept;
  EXPECT_GE(kept, static_cast<int>(0.9 * a.size())) << "labels jump between frames";
}

// A label is not put over another labelled box while there is room elsewhere: there it
// reads as that box's label. Box B stands just beyond box A, where A's label would go first.
TEST(LabelLayout, ALabelCoversNoOtherBoxWhenThereIsRoom) {
  FrameDrawing d;
  d.width = d.height = 800;
  View bev;
  bev.camera.parallel_scale_m = 20;  // 20 px per metre, +x up the screen
  d.views = {bev};
  auto label = [](const char* text, double x_m, std::int64_t key) {
    Label l({x_m, 0, 0}, text, {255, 255, 255}, 14);
    l.box = Box3D{x_m, 0, 0, 4.0, 2.0, 1.5, 0.0};
    l.key = key;
    return l;
  };
  d.scene.labels = {label("1 Car 0.90", 0.0, 1), label("2 Car 0.80", 4.5, 2)};
  const Camera& cam = d.views[0].camera;
  const auto b = project_to_view(cam, {6.5, 1, 0}, 800, 800), b2 = project_to_view(cam, {2.5, -1, 0}, 800, 800);
  const PixelRect box_b{b->x(), b->y(), b2->x(), b2->y()};
  // Where A's label goes first (above A, 3 px off its top edge at x = 2 m): over B.
  const auto [w, h] = text_extent_px("1 Car 0.90", 14);
  const auto top_a = project_to_view(cam, {2.0, 0, 0}, 800, 800);
  ASSERT_TRUE(box_b.intersects({top_a->x() - 0.5 * w, top_a->y() - 3 - h, top_a->x() + 0.5 * w, top_a->y() - 3}));
  const LayoutStats st = LabelLayout().layout(d);
  ASSERT_EQ(st.placed, 2);
  for (const HudText& t : d.hud) {
    if (t.text != "1 Car 0.90") continue;
    const PixelRect r = rect_of(d, t);
    EXPECT_FALSE(r.intersects(box_b)) << "label of A at [" << r.x0 << ", " << r.y0 << ", " << r.x1 << ", " << r.y1 << "]";
    const auto bottom_a = project_to_view(cam, {-2.0, 0, 0}, 800, 800);
    EXPECT_NEAR(r.y0, bottom_a->y() + 3, 3.0) << "A's label goes below A instead";
  }
}

TEST(LabelLayout, ProjectionMatchesTheBirdsEyeCamera) {
  Camera c;
  c.orthographic = true;
  c.position = {10, 5, 200};
  c.focal_point = {10, 5, 0};
  c.view_up = {1, 0, 0};
  c.parallel_scale_m = 20;
  EXPECT_TRUE(project_to_view(c, {10, 5, 0}, 400, 200)->isApprox(Eigen::Vector2d(200, 100)));
  // 20 m ahead (+x) is the top edge; 10 m to the left (+y) is 50 px left of the centre.
  EXPECT_TRUE(project_to_view(c, {30, 5, 0}, 400, 200)->isApprox(Eigen::Vector2d(200, 0)));
  EXPECT_TRUE(project_to_view(c, {10, 15, 0}, 400, 200)->isApprox(Eigen::Vector2d(150, 100)));
  c.orthographic = false;
  EXPECT_FALSE(project_to_view(c, {10, 5, 300}, 400, 200)) << "behind the camera";
}

TEST(LabelLayout, TextExtentCoversTheGlyphs) {
  const auto [w, h] = text_extent_px("12 Car 0.93", 20);
  // Helvetica: "12 Car 0.93" is 5225 units of 1000 wide; 20 px font, 2 px padding each side.
  EXPECT_NEAR(w, std::ceil(5225 * 20 / 1000.0) + 4, 1e-9);
  EXPECT_GE(h, 25);
  EXPECT_GT(text_extent_px("WWW", 20).first, text_extent_px("iii", 20).first);
  EXPECT_EQ(text_extent_px("a\nbb", 10).second, text_extent_px("x\ny", 10).second);
}

}  // namespace
}  // namespace mot3d::viewer
