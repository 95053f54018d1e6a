// Points drawn by PointSplat and handed to GL (Renderer::set_point_splatting, the default)
// give the pixels GL's own points give: dense clouds in a bird's-eye and a perspective view
// side by side, at a window size that does not split evenly, with panels in front of and
// behind the points, at four point sizes. Depth ties and float rounding may still differ:
// at most 1 pixel in 2,000 (measured: 12-22 of 231,401 with llvmpipe; 460-710 before the
// splat snapped positions to 1/256 pixel as GL does).
#include "mot3d/viewer/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mot3d::viewer {
namespace {

FrameDrawing scene(float point_size) {
  FrameDrawing d;
  d.width = 641;
  d.height = 361;
  Layer points;
  points.kind = Layer::Kind::Points;
  points.size_px = point_size;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 150000; ++i) {
    const double a = 2 * M_PI * u(rng), range = 2 + 70 * u(rng) * u(rng);
    const bool wall = i % 4 == 0;
    points.add_vertex({range * std::cos(a), range * std::sin(a), wall ? 4 * u(rng) - 1.6 : -1.6 + 0.03 * u(rng)},
                      Rgb{static_cast<std::uint8_t>(40 + i % 200), static_cast<std::uint8_t>(i / 7 % 256),
                          static_cast<std::uint8_t>(255 - i % 190)});
  }
  Layer panels;
  panels.kind = Layer::Kind::Triangles;
  for (int k = 0; k < 12; ++k) {  // upright panels among the points
    const double x = 3 + 4 * k, y = (k % 3 - 1) * 3.0;
    panels.add_triangle({x, y - 1, -1.6}, {x, y + 1, -1.6}, {x, y + 1, 0.4}, Rgb{200, 40, 40});
    panels.add_triangle({x, y - 1, -1.6}, {x, y + 1, 0.4}, {x, y - 1, 0.4}, Rgb{200, 40, 40});
  }
  d.scene.layers = {panels, points};
  View bev;
  bev.viewport = {0, 0, 0.5, 1};
  bev.camera.position = {0, 0, 100};
  bev.camera.focal_point = {0, 0, 0};
  bev.camera.view_up = {1, 0, 0};
  bev.camera.parallel_scale_m = 30;
  View chase;
  chase.viewport = {0.5, 0, 1, 1};
  chase.bird_eye = false;
  chase.camera.orthographic = false;
  chase.camera.position = {-12, 0, 6};
  chase.camera.focal_point = {15, 0, 0};
  chase.camera.view_up = {0, 0, 1};
  d.views = {bev, chase};
  HudText hud;
  hud.text = "over the points";
  d.hud.push_back(hud);
  return d;
}

std::size_t differing(const Image& a, const Image& b) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < a.rgb.size(); k += 3)
    n += a.rgb[k] != b.rgb[k] || a.rgb[k + 1] != b.rgb[k + 1] || a.rgb[k + 2] != b.rgb[k + 2];
  return n;
}

TEST(PointSplatRender, SamePixelsAsGlPoints) {
  Renderer renderer(641, 361);
  const std::size_t pixels = 641u * 361u;
  for (float size : {1.0f, 1.5f, 2.0f, 3.0f}) {
    SCOPED_TRACE("point size " + std::to_string(size));
    renderer.set_point_splatting(false);
    const Image gl = renderer.render(scene(size));
    renderer.set_point_splatting(true);
    const Image cpu = renderer.render(scene(size));
    const Image again = renderer.render(scene(size));  // the framebuffer kept from the last frame
    ASSERT_EQ(gl.rgb.size(), cpu.rgb.size());
    std::size_t background = 0, panel = 0;
    for (std::size_t k = 0; k < gl.rgb.size(); k += 3) {
      background += gl.rgb[k] == 18 && gl.rgb[k + 1] == 18 && gl.rgb[k + 2] == 24;
      panel += cpu.rgb[k] == 200 && cpu.rgb[k + 1] == 40 && cpu.rgb[k + 2] == 40;
    }
    EXPECT_LT(background, pixels * 9 / 10) << "the points must cover the views";
    EXPECT_GT(panel, 500u) << "the panels must show in front of the points";
    EXPECT_LT(differing(gl, cpu), pixels / 2000) << "pixels that differ from GL's points";
    EXPECT_EQ(differing(cpu, again), 0u) << "the same frame twice";
  }
  // A frame without points after splatted ones (GL state left as VTK had it): the same
  // bytes as on a fresh renderer, translucent HUD backdrop included.
  FrameDrawing no_points = scene(2.0f);
  no_points.scene.layers.pop_back();
  const Image after = renderer.render(no_points);
  Renderer fresh(641, 361);
  EXPECT_EQ(differing(after, fresh.render(no_points)), 0u);
}

}  // namespace
}  // namespace mot3d::viewer
