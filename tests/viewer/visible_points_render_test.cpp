// Each view draws only the points it can show (Layer::visible_only, VisiblePoints): VTK's own
// raster (OSMesa/llvmpipe or EGL) gives exactly the same pixels as drawing every point in
// every view, for every point size, in a bird's-eye and a perspective view side by side, at a
// window size that does not split evenly, with boxes in front of and behind the points.
#include "mot3d/viewer/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mot3d::viewer {
namespace {

FrameDrawing scene(float point_size, bool visible_only) {
  FrameDrawing d;
  d.width = 641;
  d.height = 361;
  Layer points;
  points.kind = Layer::Kind::Points;
  points.size_px = point_size;
  points.visible_only = visible_only;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 150000; ++i) {
    const double a = 2 * M_PI * u(rng), range = 2 + 70 * u(rng) * u(rng);
    const bool wall = i % 4 == 0;
    points.add_vertex({range * std::cos(a), range * std::sin(a), wall ? 4 * u(rng) - 1.6 : -1.6 + 0.03 * u(rng)},
                      Rgb{static_cast<std::uint8_t>(40 + i % 200), static_cast<std::uint8_t>(i / 7 % 256),
                          static_cast<std::uint8_t>(255 - i % 190)});
  }
  d.scene.layers.push_back(points);
  Layer boxes;
  boxes.kind = Layer::Kind::Triangles;
  for (int k = 0; k < 12; ++k) {  // upright panels among the points
    const double x = 3 + 4 * k, y = (k % 3 - 1) * 3.0;
    boxes.add_triangle({x, y - 1, -1.6}, {x, y + 1, -1.6}, {x, y + 1, 0.4}, Rgb{200, 40, 40});
    boxes.add_triangle({x, y - 1, -1.6}, {x, y + 1, 0.4}, {x, y - 1, 0.4}, Rgb{200, 40, 40});
  }
  d.scene.layers.push_back(boxes);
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
  return d;
}

TEST(VisiblePointsRender, SamePixelsAsDrawingEveryPoint) {
  Renderer renderer(641, 361);
  for (float size : {1.0f, 1.5f, 2.0f, 3.0f}) {
    const Image every = renderer.render(scene(size, false));
    const Image visible = renderer.render(scene(size, true));
    ASSERT_EQ(every.rgb.size(), visible.rgb.size());
    std::size_t differ = 0, background = 0;
    for (std::size_t k = 0; k < every.rgb.size(); k += 3) {
      differ += every.rgb[k] != visible.rgb[k] || every.rgb[k + 1] != visible.rgb[k + 1] || every.rgb[k + 2] != visible.rgb[k + 2];
      background += every.rgb[k] == 18 && every.rgb[k + 1] == 18 && every.rgb[k + 2] == 24;
    }
    EXPECT_LT(background, every.rgb.size() / 3 * 9 / 10) << "size " << size << ": the points must cover the views";
    EXPECT_EQ(differ, 0u) << "size " << size << ": pixels that differ";
  }
}

}  // namespace
}  // namespace mot3d::viewer
