// Scene building without GL: geometry, colours, trails, camera framing, ground estimate,
// HUD and the trajectories figure. Expected values are worked out by hand in comments.
#include "test_scenes.hpp"

#include "mot3d/scene/colormap.hpp"
#include "mot3d/scene/scene.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace mot3d::viewer {
namespace {

using test::bare_style;
using test::make_track;

double total_length(const Layer& l) {
  double s = 0;
  for (std::size_t i = 0; i + 1 < l.vertex_count(); i += 2)
    s += std::sqrt(std::pow(l.xyz[3 * i] - l.xyz[3 * i + 3], 2) + std::pow(l.xyz[3 * i + 1] - l.xyz[3 * i + 4], 2) +
                   std::pow(l.xyz[3 * i + 2] - l.xyz[3 * i + 5], 2));
  return s;
}

TEST(Colormap, ViridisEndsAndUnknownNames) {
  const auto& v = Colormap::get("viridis");
  // matplotlib: viridis(0) = (0.267, 0.005, 0.329), viridis(1) = (0.993, 0.906, 0.144).
  EXPECT_NEAR(v.at(0.0).r, 68, 1);
  EXPECT_NEAR(v.at(0.0).b, 84, 1);
  EXPECT_NEAR(v.at(1.0).r, 253, 1);
  EXPECT_NEAR(v.at(1.0).g, 231, 1);
  EXPECT_NEAR(v.at(1.0).b, 37, 1);
  EXPECT_EQ(v.at(std::nan("")), v.at(0.0));
  EXPECT_EQ(v.at(7.0), v.at(1.0));
  EXPECT_EQ(Colormap::get("gray").at(0.5), (Rgb{128, 128, 128}));  // entry round(0.5 * 255) = 128
  try {
    Colormap::get("jet");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("viridis"), std::string::npos) << e.what();
  }
}

TEST(Colormap, IdColoursAreStableAndDistinct) {
  std::set<std::uint32_t> seen;
  for (int id = 0; id < 20; ++id) {
    const Rgb c = id_color(id);
    EXPECT_EQ(c, id_color(id));
    seen.insert((c.r << 16) | (c.g << 8) | c.b);
  }
  EXPECT_EQ(seen.size(), 20u);
  EXPECT_EQ(id_color(-3), id_color(253));  // negative IDs wrap like the palette
}

TEST(Geometry, BoxCornersFollowTheHeading) {
  // Heading +90 deg: the front points along +y, the left side along -x.
  const auto k = box_corners({1, 2, 3, 4, 2, 1, M_PI / 2});
  EXPECT_NEAR(k[0].x(), 0.0, 1e-12);  // front-left: centre + 2 m forward (+y) + 1 m left (-x)
  EXPECT_NEAR(k[0].y(), 4.0, 1e-12);
  EXPECT_NEAR(k[0].z(), 2.5, 1e-12);
  EXPECT_NEAR(k[2].x(), 2.0, 1e-12);  // rear-right
  EXPECT_NEAR(k[2].y(), 0.0, 1e-12);
  EXPECT_NEAR(k[6].z(), 3.5, 1e-12);  // top face
}

TEST(Geometry, EllipsePointsAreAtMahalanobisDistanceK) {
  Eigen::Matrix2d cov;
  cov << 3.0, 1.0, 1.0, 2.0;
  const Eigen::Matrix2d inv = cov.inverse();
  for (double k : {1.0, 2.0, 3.0}) {
    const auto pts = covariance_ellipse({5, -1}, cov, k, 40);
    ASSERT_EQ(pts.size(), 40u);
    for (const auto& p : pts) {
      const Eigen::Vector2d d = p - Eigen::Vector2d(5, -1);
      EXPECT_NEAR(std::sqrt(d.dot(inv * d)), k, 1e-9);
    }
  }
}

TEST(Scene, LowConfidenceBoxesAreDashedAtHalfTheInk) {
  Style s = bare_style();
  s.tracks.low_dash_m = 0.25;
  FrameInput hi, lo;
  hi.tracks.push_back(make_track(1, 0, 0, 4.0, 2.0, 0.9, true));
  lo.tracks.push_back(make_track(1, 0, 0, 4.0, 2.0, 0.2, false));
  TrailBook none(0);
  const auto dh = build_frame(hi, none, {}, 0, s, 200, 200);
  const auto dl = build_frame(lo, none, {}, 0, s, 200, 200);
  ASSERT_EQ(dh.scene.layers.size(), 1u);
  ASSERT_EQ(dl.scene.layers.size(), 1u);
  // 12 edges: two 4 x 2 m rectangles (12 m each) and four 1.5 m uprights = 30 m of line.
  EXPECT_NEAR(total_length(dh.scene.layers[0]), 30.0, 1e-5);
  EXPECT_EQ(dh.scene.layers[0].vertex_count(), 24u);
  // Dashes of 0.25 m with 0.25 m gaps: 4 m edges 8 dashes, 2 m edges 4, 1.5 m edges 3 -> half.
  EXPECT_NEAR(total_length(dl.scene.layers[0]), 15.0, 1e-5);
}

TEST(Scene, WhichTracksAndTheirColours) {
  Style s = bare_style();
  FrameInput in;
  in.tracks.push_back(make_track(4, 0, 0, 4, 2, 1.0, true));
  in.tracks.push_back(make_track(5, 9, 0, 4, 2, 0.0, false));
  in.tracks[1].reported = false;
  EXPECT_EQ(shown_tracks(in, s).size(), 2u);
  s.tracks.which = TrackSelection::Reported;
  ASSERT_EQ(shown_tracks(in, s).size(), 1u);
  EXPECT_EQ(shown_tracks(in, s)[0]->id, 4);
  const IdentityColors ids;
  EXPECT_EQ(track_color(in.tracks[0], true, s, ids), Colormap::get("viridis").at(1.0));
  EXPECT_EQ(track_color(in.tracks[0], false, s, ids), id_color(4)) << "no confidence known: ID colour";
  s.tracks.color_by = TrackColoring::Id;
  EXPECT_EQ(track_color(in.tracks[1], true, s, ids), id_color(5));
  s.tracks.color_by = TrackColoring::Class;
  EXPECT_EQ(track_color(in.tracks[1], true, s, ids), class_color(Category::Car));
}

// CIE76 against published CIELAB values of sRGB primaries (D65).
TEST(Colormap, DeltaEMatchesCielab) {
  EXPECT_NEAR(delta_e({0, 0, 0}, {255, 255, 255}), 100.0, 0.01);
  EXPECT_NEAR(delta_e({255, 0, 0}, {0, 0, 0}), std::sqrt(53.24 * 53.24 + 80.09 * 80.09 + 67.20 * 67.20), 0.1);
  EXPECT_NEAR(delta_e({0, 255, 0}, {255, 255, 255}), std::sqrt(12.28 * 12.28 + 86.18 * 86.18 + 83.18 * 83.18), 0.2);
  EXPECT_DOUBLE_EQ(delta_e({10, 20, 30}, {10, 20, 30}), 0.0);
}

// Tracks alive together, born over the frames with IDs that collide modulo the palette:
// up to 50 of them differ by at least IdentityColors::kMinDeltaE (150: at least 14.5), each
// keeps its colour in every frame, and a second run over the same frames gives the same
// colours.
double worst_identity_delta_e(std::size_t n_alive, std::map<std::int64_t, Rgb>* colours) {
  IdentityColors book;
  std::map<std::int64_t, Rgb> first;
  std::vector<std::int64_t> alive;
  for (int f = 0; f < 60; ++f) {
    for (int k = 0; k < 5 && alive.size() < n_alive; ++k)
      alive.push_back(1 + 256 * static_cast<std::int64_t>(k) + 7 * f);  // id % 256 repeats
    book.update(f, alive, {{255, 140, 0}, {160, 160, 160}, {18, 18, 24}});
    for (std::int64_t id : alive) {
      const auto [it, fresh] = first.emplace(id, book.of(id));
      EXPECT_EQ(it->second, book.of(id)) << "id " << id << " changed colour at frame " << f;
    }
  }
  double worst = 1e9;
  for (std::size_t i = 0; i < alive.size(); ++i)
    for (std::size_t j = i + 1; j < alive.size(); ++j) worst = std::min(worst, delta_e(book.of(alive[i]), book.of(alive[j])));
  if (colours) *colours = first;
  return worst;
}

TEST(Colormap, IdentityColoursForgetTracksLongGone) {
  IdentityColors book;
  for (std::int64_t f = 0; f < 2000; ++f) book.update(f, {f + 1, f + 2});  // every track lives 2 frames
  EXPECT_LE(book.remembered(), static_cast<std::size_t>(book.forget_frames() + 3)) << "memory grows with the sequence";
  EXPECT_EQ(book.of(2001), book.of(2001));
}

TEST(Colormap, IdentityColoursStaySeparatedStableAndRepeatable) {
  std::map<std::int64_t, Rgb> a, b;
  EXPECT_GE(worst_identity_delta_e(50, &a), IdentityColors::kMinDeltaE) << "two tracks alive together look alike";
  EXPECT_GE(worst_identity_delta_e(150, &b), 14.5);
  EXPECT_EQ(b.size(), 150u);
  std::map<std::int64_t, Rgb> again;
  worst_identity_delta_e(150, &again);
  EXPECT_EQ(b, again) << "the same frames give the same colours";
}


TEST(Scene, PointsInsideABoxTakeItsColour) {
  Style s = bare_style();
  s.points.show = true;
  s.points.color_by = PointColoring::Solid;
  s.points.solid = {0, 0, 0};
  s.points.tint_strength = 1.0;
  auto cloud = std::make_shared<pointcloud::PointCloud>();
  cloud->push_back(1.9f, 0.9f, 0.1f, 0);   // inside the 4 x 2 x 1.5 box at the origin (z 0..1.5)
  cloud->push_back(2.1f, 0.0f, 0.5f, 0);   // just ahead of its front face
  cloud->push_back(0.0f, 0.0f, 1.6f, 0);   // above its roof
  FrameInput in;
  in.points = cloud;
  in.tracks.push_back(make_track(1, 0, 0, 4, 2, 1.0, true));
  const auto d = build_frame(in, TrailBook(0), {}, 0, s, 200, 200);
  const Layer* pts = nullptr;
  for (const auto& l : d.scene.layers)
    if (l.kind == Layer::Kind::Points) pts = &l;
  ASSERT_NE(pts, nullptr);
  const Rgb box = Colormap::get("viridis").at(1.0);
  EXPECT_EQ((Rgb{pts->rgb[0], pts->rgb[1], pts->rgb[2]}), box);
  EXPECT_EQ((Rgb{pts->rgb[3], pts->rgb[4], pts->rgb[5]}), s.points.solid);
  EXPECT_EQ((Rgb{pts->rgb[6], pts->rgb[7], pts->rgb[8]}), s.points.solid);
}

TEST(Scene, TrailsKeepTheLastFramesAndForgetLostTracks) {
  Style s = bare_style();
  TrailBook trails(3);
  for (int f = 0; f < 6; ++f) {
    FrameInput in;
    in.frame = f;
    in.tracks.push_back(make_track(1, f, 0, 1, 1, 1, true));
    if (f < 2) in.tracks.push_back(make_track(2, 0, f, 1, 1, 1, true));
    trails.update(in, s);
  }
  const auto& t1 = trails.trail(1);
  ASSERT_EQ(t1.size(), 4u);  // the current position and 3 past ones
  EXPECT_DOUBLE_EQ(t1.front().x(), 2.0);
  EXPECT_DOUBLE_EQ(t1.back().x(), 5.0);
  EXPECT_TRUE(trails.trail(2).empty()) << "unseen for more than 3 frames";
}

TEST(Scene, CameraFollowsSmoothlyOrStaysFixed) {
  CameraStyle smooth{CameraFollow::Smooth, 0.6};
  CameraRig rig;
  rig.update({0, 0, 0, 3.1}, 0.0, smooth);
  rig.update({10, 0, 0, -3.1}, 0.1, smooth);
  const double a = 1 - std::exp(-0.1 / 0.6);  // first-order filter gain for one 0.1 s step
  EXPECT_NEAR(rig.framing().x, 10 * a, 1e-12);
  // The heading goes the short way round through pi (+0.083 rad), not back through 0.
  EXPECT_NEAR(rig.framing().yaw, 3.1 + a * (2 * M_PI - 6.2), 1e-9);
  CameraRig fixed;
  fixed.update({1, 2, 0, 0.5}, 0.0, {CameraFollow::Fixed, 0.6});
  fixed.update({50, 50, 0, 2.0}, 1.0, {CameraFollow::Fixed, 0.6});
  EXPECT_DOUBLE_EQ(fixed.framing().x, 1.0);
  EXPECT_DOUBLE_EQ(fixed.framing().yaw, 0.5);
}

TEST(Scene, GroundEstimate) {
  std::vector<FrameInput> frames(2);
  EXPECT_DOUBLE_EQ(estimate_ground_z(frames, nullptr), -1.65);
  pointcloud::PointCloud cloud;
  for (int i = 0; i < 100; ++i) cloud.push_back(5.0f + 0.1f * i, 0.0f, -1.72f, 0);  // road layer
  for (int i = 0; i < 30; ++i) cloud.push_back(8.0f, 1.0f, -1.0f + 0.05f * i, 0);  // a wall
  EXPECT_NEAR(estimate_ground_z(frames, &cloud), -1.75, 0.051);  // the 10 cm bin [-1.8, -1.7)
  GtObject g;
  g.box = {10, 0, -0.9, 4, 2, 1.6, 0};  // bottom at -1.7
  frames[1].ground_truth = {g, g, g};
  frames[1].ground_truth[2].box.z = 5;  // one outlier does not move the median
  EXPECT_NEAR(estimate_ground_z(frames, &cloud), -1.7, 1e-12);
}

TEST(Scene, ViewsAndHud) {
  Style s;
  s.ground_z_m = -1.5;
  FrameInput in;
  in.frame = 12;
  in.time = 1.2;
  in.tracks.push_back(make_track(1, 5, 0, 4, 2, 0.9, true));
  in.tracks.push_back(make_track(2, 9, 0, 4, 2, 0.3, false));
  in.tracks.push_back(make_track(3, 15, 0, 4, 2, 0.8, true));
  in.sequence_has_ground_truth = false;
  const EgoPose ego{0, 0, 0, M_PI / 2};
  const auto d = build_frame(in, TrailBook(0), ego, -1.5, s, 1280, 720);
  ASSERT_EQ(d.views.size(), 2u);
  EXPECT_TRUE(d.views[0].camera.orthographic);
  EXPECT_DOUBLE_EQ(d.views[0].viewport.x1, 0.5);
  EXPECT_NEAR(d.views[0].camera.view_up.y(), 1.0, 1e-12) << "BEV: ego forward (+y here) points up";
  EXPECT_NEAR(d.views[0].camera.focal_point.y(), s.bev.ahead_m, 1e-9);
  EXPECT_FALSE(d.views[1].camera.orthographic);
  EXPECT_LT(d.views[1].camera.position.y(), 0.0) << "chase camera behind the ego";
  ASSERT_FALSE(d.hud.empty());
  EXPECT_NE(d.hud[0].text.find("frame 000012"), std::string::npos) << d.hud[0].text;
  EXPECT_NE(d.hud[0].text.find("2 high, 1 low"), std::string::npos) << d.hud[0].text;
  bool gt_legend = false, det_legend = false;
  for (const auto& h : d.hud) {
    gt_legend |= h.text.find("ground truth") != std::string::npos;
    det_legend |= h.text.find("detections") != std::string::npos && h.text.find("____") != std::string::npos;
  }
  EXPECT_FALSE(gt_legend) << "no ground truth in the sequence: not in the legend";
  EXPECT_TRUE(det_legend);
  ASSERT_TRUE(d.color_bar.has_value());
  EXPECT_EQ(d.color_bar->view, 1u);
  // Labels only for the two high-confidence tracklets by default, one each, about their
  // box (LabelLayout places it beside the box in every view), keyed by the track ID.
  std::vector<const Label*> tracks;
  for (const Label& l : d.scene.labels)
    if (l.box) tracks.push_back(&l);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0]->text.rfind("1 Car", 0), 0u) << tracks[0]->text;
  EXPECT_EQ(tracks[0]->key, 1);
  EXPECT_NEAR(tracks[0]->box->x, 5.0, 1e-9);
  EXPECT_GT(tracks[0]->priority, 1000.0) << "high confidence first";
}

TEST(Scene, TallFramesScaleSizesUp) {
  Style s;
  FrameInput in;
  in.tracks.push_back(make_track(1, 5, 0, 4, 2, 0.9, true));
  const auto hd = build_frame(in, TrailBook(0), {}, 0, s, 1280, 720);
  const auto uhd = build_frame(in, TrailBook(0), {}, 0, s, 3840, 2160);
  ASSERT_EQ(hd.scene.layers.size(), uhd.scene.layers.size());
  for (std::size_t i = 0; i < hd.scene.layers.size(); ++i)
    EXPECT_FLOAT_EQ(uhd.scene.layers[i].size_px, 3 * hd.scene.layers[i].size_px);
  EXPECT_EQ(uhd.hud[0].font_px, 3 * s.hud.font_px);
  const auto small = build_frame(in, TrailBook(0), {}, 0, s, 200, 100);
  EXPECT_EQ(small.hud[0].font_px, s.hud.font_px) << "never scaled down";
}

TEST(Scene, TrajectoriesHaveAPanelPerSource) {
  Style s = bare_style();
  std::vector<FrameInput> frames(5);
  for (int f = 0; f < 5; ++f) {
    frames[f].frame = f;
    frames[f].tracks.push_back(make_track(7, f, 0, 4, 2, 0.9, true));
    frames[f].tracks.push_back(make_track(8, f, 5, 4, 2, 0.2, false));
    frames[f].tracks[1].reported = false;  // a tentative tracklet: not in the figure
    GtObject g;
    g.id = 3;
    g.box = {double(f), 0.5, 0.75, 4, 2, 1.5, 0};
    frames[f].ground_truth.push_back(g);
  }
  const auto d = build_trajectories(frames, 0, s, 900, 300);
  EXPECT_EQ(d.views.size(), 2u) << "tracks and ground truth; no detections given";
  ASSERT_GE(d.hud.size(), 2u);
  EXPECT_NE(d.hud[0].text.find("tracks: 1 IDs"), std::string::npos) << d.hud[0].text;
  EXPECT_NE(d.hud[1].text.find("ground truth: 1 IDs"), std::string::npos) << d.hud[1].text;
}

}  // namespace
}  // namespace mot3d::viewer
