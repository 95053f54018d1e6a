// PointSplat follows OpenGL's rule for points (the pixels whose centres lie in the point's
// square), keeps the nearer point (the later on a tie), writes only inside its view and
// draws nothing for a point whose centre is clipped.
#include "mot3d/scene/point_splat.hpp"

#include <gtest/gtest.h>

namespace mot3d::viewer {
namespace {

constexpr int kW = 40, kH = 30;

// World x, y in metres = window pixels (0..kW, 0..kH); z in [-1, 1] is the depth.
Eigen::Matrix4d pixels_to_clip() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2.0 / kW;
  m(0, 3) = -1;
  m(1, 1) = 2.0 / kH;
  m(1, 3) = -1;
  return m;
}

Layer one_point(double x, double y, double z, float size, Rgb c) {
  Layer l;
  l.kind = Layer::Kind::Points;
  l.size_px = size;
  l.add_vertex({x, y, z}, c);
  return l;
}

// The pixels the last finished frame wrote (depth nearer than the far plane).
std::vector<std::pair<int, int>> written(const PointSplat& s) {
  std::vector<std::pair<int, int>> out;
  for (int y = 0; y < s.height(); ++y)
    for (int x = 0; x < s.width(); ++x)
      if (s.depth()[static_cast<std::size_t>(y) * s.width() + x] < 1.0f) out.emplace_back(x, y);
  return out;
}

const Rgb kBg{18, 18, 24}, kRed{255, 0, 0}, kBlue{0, 0, 255};

// One frame: clear, draw each layer through `m` into the whole buffer, finish.
void frame(PointSplat& s, const std::vector<Layer>& layers, const Eigen::Matrix4d& m = pixels_to_clip()) {
  s.clear(kW, kH, kBg);
  for (const Layer& l : layers) s.draw(l, m, 0, 0, kW, kH);
  s.finish();
}

TEST(PointSplat, ClearFillsBackgroundAndFarDepth) {
  PointSplat s;
  frame(s, {});
  EXPECT_EQ(s.rgba().size(), 1u * kW * kH);
  EXPECT_EQ(s.at(0, 0), kBg);
  EXPECT_EQ(s.at(kW - 1, kH - 1), kBg);
  EXPECT_TRUE(written(s).empty());
}

TEST(PointSplat, PixelsWhoseCentresLieInTheSquare) {
  PointSplat s;
  frame(s, {one_point(10.5, 5.5, 0, 1.0f, kRed)});
  EXPECT_EQ(written(s), (std::vector<std::pair<int, int>>{{10, 5}}));
  EXPECT_EQ(s.at(10, 5), kRed);
  EXPECT_FLOAT_EQ(s.depth()[5 * kW + 10], 0.5f);  // z = 0 is the middle of the depth range

  frame(s, {one_point(10.0, 5.0, 0, 2.0f, kRed)});  // size 2 at a pixel corner: the four pixels around it
  EXPECT_EQ(written(s), (std::vector<std::pair<int, int>>{{9, 4}, {10, 4}, {9, 5}, {10, 5}}));

  // size 1.5: the square [9.45, 10.95) x [4.45, 5.95) holds centres 9.5, 10.5 and 4.5, 5.5
  frame(s, {one_point(10.2, 5.2, 0, 1.5f, kRed)});
  EXPECT_EQ(written(s), (std::vector<std::pair<int, int>>{{9, 4}, {10, 4}, {9, 5}, {10, 5}}));

  frame(s, {one_point(3.5, 3.5, 0, 0.2f, kRed)});  // below one pixel: drawn as one pixel, as GL does
  EXPECT_EQ(written(s), (std::vector<std::pair<int, int>>{{3, 3}}));
}

TEST(PointSplat, TheNearerPointShowsTheLaterOnATie) {
  PointSplat s;
  const Layer red_front = one_point(10.5, 5.5, -0.5, 1.0f, kRed), blue_behind = one_point(10.5, 5.5, 0.5, 1.0f, kBlue);
  frame(s, {red_front, blue_behind});
  EXPECT_EQ(s.at(10, 5), kRed);
  frame(s, {blue_behind, red_front});
  EXPECT_EQ(s.at(10, 5), kRed);
  const Layer blue_nearest = one_point(10.5, 5.5, -0.9, 1.0f, kBlue), red_tie = one_point(10.5, 5.5, -0.9, 1.0f, kRed);
  frame(s, {red_front, blue_nearest});
  EXPECT_EQ(s.at(10, 5), kBlue);
  frame(s, {red_front, blue_nearest, red_tie});  // a tie: the later
  EXPECT_EQ(s.at(10, 5), kRed);
}

TEST(PointSplat, OnlyInsideItsViewAndNothingForAClippedCentre) {
  PointSplat s;
  // A view of the left half: a wide point on its right edge stops at the edge.
  Eigen::Matrix4d half = pixels_to_clip();
  half(0, 0) = 2.0 / (kW / 2);
  s.clear(kW, kH, kBg);
  s.draw(one_point(19.5, 10.5, 0, 5.0f, kRed), half, 0, 0, kW / 2, kH);
  s.finish();
  for (const auto& [x, y] : written(s)) EXPECT_LT(x, kW / 2);
  EXPECT_EQ(written(s).size(), 3u * 5u);  // columns 17..19, rows 8..12
  // Centre just outside the view (and beyond the far plane): nothing, though the square would reach in.
  frame(s, {one_point(-0.2, 10.5, 0, 5.0f, kRed), one_point(5.5, 10.5, 1.5, 5.0f, kRed)});
  EXPECT_TRUE(written(s).empty());
  // A view placed at an offset: window coordinates start at its origin.
  s.clear(kW, kH, kBg);
  s.draw(one_point(0.5, 0.5, 0, 1.0f, kRed), half, 20, 3, kW / 2, kH - 3);
  s.finish();
  EXPECT_EQ(written(s), (std::vector<std::pair<int, int>>{{20, 3}}));
}

TEST(PointSplat, EachFrameStartsEmpty) {
  // finish() leaves the buffer cleared, so that the next clear() of the same size has
  // nothing to do: nothing of one frame may show in the next, nor after a new background.
  PointSplat s;
  frame(s, {one_point(10.5, 5.5, 0, 1.0f, kRed)});
  frame(s, {one_point(20.5, 5.5, 0, 1.0f, kBlue)});
  EXPECT_EQ(written(s), (std::vector<std::pair<int, int>>{{20, 5}}));
  EXPECT_EQ(s.at(10, 5), kBg);
  const Rgb other{1, 2, 3};
  s.clear(kW, kH, other);
  s.finish();
  EXPECT_EQ(s.at(20, 5), other);
  EXPECT_EQ(s.at(0, 0), other);
  s.clear(kW + 1, kH, kBg);  // a new size
  s.finish();
  EXPECT_EQ(s.rgba().size(), static_cast<std::size_t>(kW + 1) * kH);
  EXPECT_TRUE(written(s).empty());
}

}  // namespace
}  // namespace mot3d::viewer
