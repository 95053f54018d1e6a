// Pixel checks on tiny known scenes, rendered headless (DISPLAY unset).
// Expected colours come from matplotlib's published viridis endpoints, expected
// positions from the camera set-up in test_scenes.hpp: 10 px per metre, x up, y left.
#include "test_scenes.hpp"

#include "mot3d/viewer/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace mot3d::viewer {
namespace {

using test::bare_style;
using test::make_track;

// matplotlib's viridis(0.0) and viridis(1.0), rounded to 8 bits.
constexpr Rgb kViridis0{68, 1, 84};
constexpr Rgb kViridis1{253, 231, 37};

bool near(Rgb a, Rgb b, int tol) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

std::string str(Rgb c) {
  return "(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + ")";
}

int pix(double continuous) { return static_cast<int>(std::floor(continuous)); }

Image render(const FrameInput& in, const Style& style, int w = 200, int h = 200) {
  static Renderer renderer(w, h);  // one context for the suite, like one render job
  TrailBook trails(style.tracks.trail_frames);
  trails.update(in, style);
  return renderer.render(build_frame(in, trails, in.ego, style.ground_z_m.value_or(0.0), style, w, h));
}

// Bounding box of pixels of colour c (within tol): {min col, max col, min row, max row}.
std::array<int, 4> extent_of(const Image& img, Rgb c, int tol) {
  std::array<int, 4> e{img.width, -1, img.height, -1};
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (near(img.at(x, y), c, tol)) {
        e[0] = std::min(e[0], x), e[1] = std::max(e[1], x);
        e[2] = std::min(e[2], y), e[3] = std::max(e[3], y);
      }
  return e;
}

TEST(RenderPixels, EmptySceneIsBackgroundEverywhere) {
  const Style s = bare_style();
  const Image img = render(FrameInput{}, s);
  ASSERT_EQ(img.width, 200);
  ASSERT_EQ(img.height, 200);
  for (int y = 0; y < 200; y += 7)
    for (int x = 0; x < 200; x += 7) ASSERT_EQ(img.at(x, y), s.background) << "at " << x << "," << y;
}

TEST(RenderPixels, BoxEdgeHasTheConfidenceColour) {
  const Style s = bare_style();
  FrameInput in;
  // Front edge of the first box at x = 7.05 m (row 29), from y = -1 to 1 (columns 90-110).
  in.tracks.push_back(make_track(1, 5.0, 0.0, 4.1, 2.0, 1.0, true));
  // A zero-confidence box on the other side: rear edge at x = -7.05 m (row 170).
  in.tracks.push_back(make_track(2, -5.0, 0.0, 4.1, 2.0, 0.0, true));
  const Image img = render(in, s);

  const Rgb top = img.at(100, pix(test::row_of(7.05)));
  EXPECT_TRUE(near(top, kViridis1, 2)) << "confidence 1 edge is " << str(top);
  const Rgb bottom = img.at(100, pix(test::row_of(-7.05)));
  EXPECT_TRUE(near(bottom, kViridis0, 2)) << "confidence 0 edge is " << str(bottom);
  // Inside the box (nothing drawn there) and well outside it: background.
  EXPECT_EQ(img.at(100, pix(test::row_of(5.0))), s.background);
  EXPECT_EQ(img.at(20, 20), s.background);
  // The edge ends at the box sides (y = +-1 m): columns 90 and 110, give or take the width.
  const auto e = extent_of(img, kViridis1, 2);
  EXPECT_NEAR(e[0], test::col_of(1.0), 2.0);
  EXPECT_NEAR(e[1], test::col_of(-1.0), 2.0);
  EXPECT_NEAR(e[2], test::row_of(7.05), 2.0);
  EXPECT_NEAR(e[3], test::row_of(2.95), 2.0);
}

TEST(RenderPixels, LowConfidenceOutlineIsDashed) {
  Style s = bare_style();
  s.tracks.low_dash_m = 0.5;  // 5 px dashes, 5 px gaps
  FrameInput in;
  in.tracks.push_back(make_track(1, 0.0, 0.0, 8.1, 8.0, 1.0, false));  // front edge row 59, 80 px long
  in.tracks.push_back(make_track(2, 0.0, 0.0, 2.0, 2.0, 1.0, true));   // a solid one for contrast
  const Image img = render(in, s);
  const int dashed_row = pix(test::row_of(4.05));
  int on = 0, off = 0, changes = 0;
  bool last = false;
  for (int x = pix(test::col_of(3.5)); x <= pix(test::col_of(-3.5)); ++x) {
    const bool lit = near(img.at(x, dashed_row), kViridis1, 2);
    (lit ? on : off)++;
    if (x > pix(test::col_of(3.5)) && lit != last) ++changes;
    last = lit;
  }
  EXPECT_GT(on, 20) << "dashes missing";
  EXPECT_GT(off, 20) << "gaps missing";
  EXPECT_GE(changes, 10) << "expected alternating dashes along 7 m";
  // The solid box's front edge (x = 1 m) is lit all along.
  for (int x = pix(test::col_of(0.8)); x <= pix(test::col_of(-0.8)); ++x)
    EXPECT_TRUE(near(img.at(x, pix(test::row_of(1.0))), kViridis1, 2)) << "gap in solid edge at column " << x;
}

// The 1-sigma ellipse of a diagonal covariance reaches sigma_x along x and sigma_y along y;
// for any covariance the ellipse's axis-aligned half extents are k*sqrt(S_xx), k*sqrt(S_yy).
TEST(RenderPixels, EllipseExtentMatchesCovariance) {
  Style s = bare_style();
  s.prediction.show = true;
  s.prediction.sigmas = {1.0};
  s.prediction.line_to_prediction = false;
  s.prediction.line_width_px = 1;
  s.tracks.show = true;
  struct Case {
    Eigen::Matrix2d cov;
    double half_x_m, half_y_m;
  };
  Eigen::Matrix2d diag, rotated;
  diag << 4.0, 0.0, 0.0, 1.0;     // sigma_x 2 m, sigma_y 1 m
  rotated << 3.0, 1.0, 1.0, 3.0;  // eigenvalues 4 and 2 on the diagonals: half extents sqrt(3)
  for (const Case& c : {Case{diag, 2.0, 1.0}, Case{rotated, std::sqrt(3.0), std::sqrt(3.0)}}) {
    FrameInput in;
    TrackReport t = make_track(7, 8.5, 8.5, 0.2, 0.2, 1.0, true);  // tiny box in the corner
    t.predicted_xy = {-3.0, 2.0};
    t.predicted_cov_xy = c.cov;
    in.tracks.push_back(t);
    const Image img = render(in, s);
    // Only the ellipse is in the lower part of the image.
    std::array<int, 4> e{200, -1, 200, -1};
    for (int y = 60; y < 200; ++y)
      for (int x = 0; x < 200; ++x)
        if (img.at(x, y) != s.background) {
          e[0] = std::min(e[0], x), e[1] = std::max(e[1], x);
          e[2] = std::min(e[2], y), e[3] = std::max(e[3], y);
        }
    const double cx = test::col_of(2.0), cy = test::row_of(-3.0);
    EXPECT_NEAR(e[0] + 0.5, cx - 10 * c.half_y_m, 1.5) << "left";
    EXPECT_NEAR(e[1] + 0.5, cx + 10 * c.half_y_m, 1.5) << "right";
    EXPECT_NEAR(e[2] + 0.5, cy - 10 * c.half_x_m, 1.5) << "top";
    EXPECT_NEAR(e[3] + 0.5, cy + 10 * c.half_x_m, 1.5) << "bottom";
    EXPECT_EQ(img.at(pix(cx), pix(cy)), s.background) << "an ellipse outline, not a filled disc";
  }
}

TEST(RenderPixels, PointsAreDrawnWhereTheyAre) {
  Style s = bare_style();
  s.points.show = true;
  s.points.color_by = PointColoring::Solid;
  s.points.solid = {250, 10, 200};
  s.points.size_px = 3;
  auto cloud = std::make_shared<pointcloud::PointCloud>();
  cloud->push_back(3.05f, -4.05f, 0.2f, 0.f);  // column 140, row 69
  FrameInput in;
  in.points = cloud;
  const Image img = render(in, s);
  EXPECT_EQ(img.at(pix(test::col_of(-4.05)), pix(test::row_of(3.05))), s.points.solid);
  EXPECT_EQ(img.at(pix(test::col_of(4.05)), pix(test::row_of(3.05))), s.background);  // mirrored spot
  EXPECT_EQ(img.at(pix(test::col_of(-4.05)), pix(test::row_of(-3.05))), s.background);
}

TEST(RenderPixels, FullStyleFrameIsNotBlankAndRendersTwiceIdentically) {
  Style s;  // defaults: both views, grid, HUD, labels, legend, ego
  s.ground_z_m = -1.0;
  FrameInput in;
  in.frame = 3;
  in.time = 0.3;
  for (int i = 0; i < 6; ++i) {
    TrackReport t = make_track(i, 6.0 + 4 * i, -6.0 + 2.5 * i, 4.0, 1.8, 0.15 * i + 0.1, i % 2 == 0);
    t.box.z = -0.25;
    t.predicted_cov_xy << 0.5, 0.1, 0.1, 0.3;
    in.tracks.push_back(t);
  }
  Detection d;
  d.box = {10, 3, -0.25, 4, 1.8, 1.5, 0.3};
  in.detections.push_back(d);
  const Image a = render(in, s, 320, 180);
  const Image b = render(in, s, 320, 180);
  ASSERT_EQ(a.width, 320);
  ASSERT_EQ(a.height, 180);
  std::size_t lit = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) lit += a.at(x, y) != s.background;
  EXPECT_GT(lit, 2000u) << "almost nothing drawn";
  EXPECT_TRUE(a.rgb == b.rgb) << "two renders of the same scene differ";
  // A renderer of its own (a fresh GL context) gives the same bytes too.
  Renderer other(320, 180);
  TrailBook trails(s.tracks.trail_frames);
  trails.update(in, s);
  EXPECT_TRUE(other.render(build_frame(in, trails, in.ego, -1.0, s, 320, 180)).rgb == a.rgb);
}

TEST(RenderPixels, ResizesBetweenFrames) {
  const Style s = bare_style();
  EXPECT_EQ(render(FrameInput{}, s, 64, 48).width, 64);
  const Image big = render(FrameInput{}, s, 300, 100);
  EXPECT_EQ(big.width, 300);
  EXPECT_EQ(big.height, 100);
  EXPECT_EQ(big.at(299, 99), s.background);
}

// The colour bar sits at the right edge of a view, often over a wall of points: its tick
// labels and title are drawn on the HUD's dark backdrop, so light text stays readable over a
// light scene. Measured: the label column of the bar's box over a white wall.
TEST(RenderPixels, ColorBarLabelsStayReadableOverALightScene) {
  FrameDrawing d;
  d.width = 400;
  d.height = 300;
  Layer wall;  // white, filling the whole view
  wall.kind = Layer::Kind::Triangles;
  wall.add_triangle({-100, -100, 0}, {100, -100, 0}, {100, 100, 0}, Rgb{255, 255, 255});
  wall.add_triangle({-100, -100, 0}, {100, 100, 0}, {-100, 100, 0}, Rgb{255, 255, 255});
  d.scene.layers = {wall};
  View v;
  v.camera.position = {0, 0, 50};
  v.camera.view_up = {1, 0, 0};
  d.views = {v};
  ColorBar bar;
  bar.title = "confidence";
  bar.font_px = 14;
  bar.x = 0.8;
  d.color_bar = bar;
  static Renderer renderer(d.width, d.height);
  const Image img = renderer.render(d);
  // The bar's box spans x 0.8-0.89 and y 0.25-0.75 of the view (VTK's scalar bar); its colour
  // ramp takes the left part, the tick labels the right. Backdrop pixels blend the background
  // (18, 18, 24) at 0.7 over the white: about 89 each channel.
  int dark = 0, all = 0;
  for (int y = static_cast<int>(0.27 * d.height); y < static_cast<int>(0.73 * d.height); ++y)
    for (int x = static_cast<int>(0.85 * d.width); x < static_cast<int>(0.89 * d.width); ++x, ++all) {
      const Rgb c = img.at(x, y);
      if (c.r < 150 && c.g < 150 && c.b < 150) ++dark;
    }
  EXPECT_GT(dark, all / 10) << dark << " of " << all << " pixels beside the ramp are dark";
}

TEST(RenderPixels, OversizedBufferGivesAClearError) {
  try {
    Renderer r(20000, 64);  // beyond every software renderer's 16384 limit
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("20000x64"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mot3d::viewer
