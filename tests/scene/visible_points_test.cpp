// VisiblePoints without VTK: a small reference raster (OpenGL's rule for non-smooth points:
// a point of size s covers the pixels whose centres lie in its s x s square; the depth test
// keeps the nearer, the later on a tie) draws every point and then only the selected ones;
// the two pictures must be the same, and the selection must drop most of a dense cloud.
// tests/viewer/visible_points_render_test.cpp checks the same against VTK's own raster.
#include "mot3d/scene/label_layout.hpp"
#include "mot3d/scene/visible_points.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mot3d::viewer {
namespace {

struct Raster {
  int w, h;
  std::vector<float> depth;
  std::vector<int> colour;  // index of the point shown, -1 none
};

Raster draw(const Layer& l, const Camera& c, int w, int h) {
  Raster r{w, h, std::vector<float>(static_cast<std::size_t>(w) * h, 1e30f), std::vector<int>(static_cast<std::size_t>(w) * h, -1)};
  const Eigen::Vector3d forward = (c.focal_point - c.position).normalized();
  const double s = std::max(1.0f, l.size_px);
  for (std::size_t i = 0; i < l.vertex_count(); ++i) {
    const Eigen::Vector3d p(l.xyz[3 * i], l.xyz[3 * i + 1], l.xyz[3 * i + 2]);
    const double depth = (p - c.position).dot(forward);
    if (depth < c.near_m || depth > c.far_m) continue;
    const auto px = project_to_view(c, p, w, h);
    if (!px || px->x() < 0 || px->y() < 0 || px->x() >= w || px->y() >= h) continue;  // clipped by its centre
    for (int y = 0; y < h; ++y) {
      if (!(y + 0.5 >= px->y() - 0.5 * s && y + 0.5 < px->y() + 0.5 * s)) continue;
      for (int x = 0; x < w; ++x) {
        if (!(x + 0.5 >= px->x() - 0.5 * s && x + 0.5 < px->x() + 0.5 * s)) continue;
        const std::size_t k = static_cast<std::size_t>(y) * w + x;
        if (static_cast<float>(depth) <= r.depth[k]) {
          r.depth[k] = static_cast<float>(depth);
          r.colour[k] = l.rgb[3 * i] | l.rgb[3 * i + 1] << 8 | l.rgb[3 * i + 2] << 16;
        }
      }
    }
  }
  return r;
}

// A dense cloud: ground rings near the sensor and a few walls, colours that tell points apart.
Layer dense_cloud(float size_px, std::size_t n) {
  Layer l;
  l.kind = Layer::Kind::Points;
  l.size_px = size_px;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2 * M_PI * u(rng), range = 2 + 60 * u(rng) * u(rng);
    const bool wall = i % 5 == 0;
    const Eigen::Vector3d p(range * std::cos(a), range * std::sin(a), wall ? 3 * u(rng) : -1.6 + 0.02 * u(rng));
    l.add_vertex(p, Rgb{static_cast<std::uint8_t>(i & 255), static_cast<std::uint8_t>((i >> 8) & 255),
                        static_cast<std::uint8_t>(i >> 16)});
  }
  return l;
}

Camera bev() {
  Camera c;
  c.position = {0, 0, 100};
  c.focal_point = {0, 0, 0};
  c.view_up = {1, 0, 0};
  c.parallel_scale_m = 20;
  return c;
}

Camera chase() {
  Camera c;
  c.orthographic = false;
  c.position = {-10, 0, 5};
  c.focal_point = {15, 0, 0};
  c.view_up = {0, 0, 1};
  c.view_angle_deg = 50;
  return c;
}

TEST(VisiblePoints, SamePictureWithFarFewerPoints) {
  VisiblePoints select;
  for (float size : {1.0f, 1.5f, 2.0f, 3.0f})
    for (const Camera& cam : {bev(), chase()}) {
      const Layer all = dense_cloud(size, 60000);
      Layer some;
      select.select(all, cam, 161, 97, some);
      const std::string what = "size " + std::to_string(size) + (cam.orthographic ? " bev" : " chase");
      EXPECT_EQ(some.size_px, all.size_px);
      EXPECT_LT(some.vertex_count(), all.vertex_count() / 2) << what;
      const Raster a = draw(all, cam, 161, 97), b = draw(some, cam, 161, 97);
      std::size_t differ = 0, drawn = 0;
      for (std::size_t k = 0; k < a.colour.size(); ++k) differ += a.colour[k] != b.colour[k], drawn += a.colour[k] >= 0;
      EXPECT_GT(drawn, 1000u) << what;
      EXPECT_EQ(differ, 0u) << what << ": " << some.vertex_count() << " of " << all.vertex_count() << " kept";
    }
}

TEST(VisiblePoints, TranslucentOrNonPointLayersPassUnchanged) {
  VisiblePoints select;
  Layer half = dense_cloud(1.5f, 5000);
  half.opacity = 0.5f;
  Layer out;
  select.select(half, bev(), 100, 100, out);
  EXPECT_EQ(out.xyz, half.xyz);
  EXPECT_EQ(out.rgb, half.rgb);
}

TEST(VisiblePoints, NothingOutsideTheViewOrBehindTheCamera) {
  VisiblePoints select;
  Layer l;
  l.kind = Layer::Kind::Points;
  l.add_vertex({-30, 0, 0}, Rgb{1, 2, 3});   // behind the chase camera
  l.add_vertex({20, 200, 0}, Rgb{1, 2, 3});  // far to the side
  l.add_vertex({20, 0, 0}, Rgb{9, 9, 9});    // in view
  Layer out;
  select.select(l, chase(), 200, 100, out);
  ASSERT_EQ(out.vertex_count(), 1u);
  EXPECT_EQ(out.rgb[0], 9);
}

// Buffers are kept between frames: a second, different cloud gives its own answer, not a
// mix with the first frame's winners.
TEST(VisiblePoints, ReusedSelectorForgetsTheLastFrame) {
  VisiblePoints select;
  Layer out;
  select.select(dense_cloud(1.5f, 20000), bev(), 120, 80, out);
  Layer second;
  second.kind = Layer::Kind::Points;
  second.size_px = 1.5f;
  second.add_vertex({1.013, 2.017, 0}, Rgb{5, 5, 5});
  select.select(second, bev(), 120, 80, out);
  EXPECT_EQ(out.vertex_count(), 1u);
}

}  // namespace
}  // namespace mot3d::viewer
