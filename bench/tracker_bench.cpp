// Per-frame cost of Tracker::step with N cars moving on a grid (steady state:
// every object tracked, ~5% missed and ~5% clutter detections per frame).
#include "mot3d/tracker.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

using namespace mot3d;

namespace {

std::vector<std::vector<Detection>> make_scene(int n, int frames) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  std::vector<std::vector<Detection>> out(static_cast<std::size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    for (int i = 0; i < n; ++i) {
      if (u(rng) < 0.05) continue;  // missed
      Detection d;
      d.category = Category::Car;
      const double x0 = (i % side) * 12.0, y0 = (i / side) * 8.0;  // metres apart
      d.box = {x0 + 1.0 * f + noise(rng), y0 + noise(rng), 0.8, 4.2, 1.8, 1.6, 0.0};
      d.score = 1.0;
      out[static_cast<std::size_t>(f)].push_back(d);
    }
    for (int k = 0; k < n / 20; ++k) {  // clutter
      Detection d;
      d.category = Category::Car;
      d.box = {u(rng) * side * 12.0, u(rng) * side * 8.0, 0.8, 4, 1.8, 1.6, u(rng) * 6 - 3};
      d.score = 0.1;
      out[static_cast<std::size_t>(f)].push_back(d);
    }
  }
  return out;
}

void BM_TrackerStep(benchmark::State& state, LapSolverKind solver) {
  const int n = static_cast<int>(state.range(0));
  const int warmup = 10, frames = 200;
  const auto scene = make_scene(n, warmup + frames);
  TrackerConfig cfg = ground_preset();
  cfg.solver = solver;
  Tracker tracker(cfg);
  std::int64_t f = 0;
  for (; f < warmup; ++f) tracker.step(f, f * 0.1, scene[static_cast<std::size_t>(f)]);
  for (auto _ : state) {
    const auto& dets = scene[static_cast<std::size_t>(warmup + (f - warmup) % frames)];
    benchmark::DoNotOptimize(tracker.step(f, f * 0.1, dets));
    ++f;
  }
  state.counters["tracks"] = static_cast<double>(tracker.size());
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK_CAPTURE(BM_TrackerStep, greedy, LapSolverKind::Greedy)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TrackerStep, hungarian, LapSolverKind::Hungarian)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
