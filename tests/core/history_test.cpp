#include "bounded_history.hpp"
#include "tracklet.hpp"

#include <gtest/gtest.h>

using namespace mot3d;

TEST(BoundedHistory, KeepsTheNewestItems) {
  BoundedHistory<int> h(3);
  for (int i = 0; i < 10; ++i) h.push(i);
  ASSERT_EQ(h.size(), 3u);
  EXPECT_EQ(h[0], 7);
  EXPECT_EQ(h[2], 9);
  BoundedHistory<int> g(3);
  g.push(100);
  h.append(g);
  EXPECT_EQ(h[0], 8);
  EXPECT_EQ(h.back(), 100);
}

TEST(BoundedHistory, TrackletMemoryDoesNotGrowWithSequenceLength) {
  ClassConfig cfg;
  Detection d;
  d.category = Category::Car;
  d.box = {0, 0, 0, 4, 2, 1.5, 0};
  Tracklet t(1, Category::Car, d, 0, 0.0, cfg, MotionModelKind::CTRV, 16);
  for (int i = 1; i < 10000; ++i) t.history.push({i, 0.1 * i, d.box});
  EXPECT_EQ(t.history.size(), 16u);
  EXPECT_EQ(t.history.back().frame, 9999);
  EXPECT_EQ(t.sizes.capacity(), static_cast<std::size_t>(cfg.size_window));
}
