// parallel_for: every task once, whatever the thread count; the first exception rethrown.
#include "mot3d/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace {

TEST(ParallelFor, RunsEveryTaskOnce) {
  for (int jobs : {0, 1, 2, 7, 64}) {
    std::vector<std::atomic<int>> hits(100);
    mot3d::parallel_for(hits.size(), jobs, [&](std::size_t i) { ++hits[i]; });
    for (const auto& h : hits) EXPECT_EQ(h.load(), 1) << jobs << " jobs";
  }
  mot3d::parallel_for(0, 4, [](std::size_t) { FAIL() << "no task to run"; });
}

TEST(ParallelFor, RethrowsTheFirstError) {
  std::atomic<int> ran{0};
  EXPECT_THROW(mot3d::parallel_for(1000, 1,
                                   [&](std::size_t i) {
                                     ++ran;
                                     if (i == 3) throw std::runtime_error("task 3");
                                   }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 4);  // one thread: tasks 0..3, then nothing new starts
}

}  // namespace
