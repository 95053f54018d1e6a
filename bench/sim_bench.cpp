// Simulator speed: one 64 x 1800 LiDAR revolution against N objects (the target:
// 50 objects well under 100 ms on one core), and a whole frame of the demo scenario
// (ray casting, labels, detections). Medians of 5 repetitions.
#include "mot3d/sim/random.hpp"
#include "mot3d/sim/raycast.hpp"
#include "mot3d/sim/scenario_yaml.hpp"
#include "mot3d/sim/simulator.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace mot3d::sim;

// N car-shaped objects on the ground, 5-80 m away, all around the sensor.
std::vector<CastObject> scene(int n) {
  Rng place(2024);
  std::vector<CastObject> objs;
  for (int i = 0; i < n; ++i) {
    const double r = place.uniform(5, 80), a = place.uniform(-3.14159, 3.14159);
    CastObject o;
    o.l = place.uniform(3.8, 4.8);
    o.w = 1.8;
    o.h = 1.5;
    o.x = r * std::cos(a);
    o.y = r * std::sin(a);
    o.z = -1.73 + o.h / 2;
    o.yaw = place.uniform(-3.14159, 3.14159);
    o.parts = make_parts(Shape::Car, o.l, o.w, o.h);
    objs.push_back(o);
  }
  return objs;
}

void BM_CastScan(benchmark::State& state) {
  const LidarConfig lidar;  // 64 beams, 0.2 deg, 120 m
  const auto objs = scene(static_cast<int>(state.range(0)));
  std::size_t points = 0;
  for (auto _ : state) {
    Rng rng(1);
    const Scan s = cast_scan(lidar, objs, rng);
    points = s.num_points();
    benchmark::DoNotOptimize(s.points.data());
  }
  state.counters["rays"] = static_cast<double>(lidar.beams * lidar.columns());
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_CastScan)->Arg(0)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond)
    ->Repetitions(5)->ReportAggregatesOnly(true);

// The same revolution without culling (every ray against every object), for comparison.
void BM_CastBruteForce(benchmark::State& state) {
  const LidarConfig lidar;
  const auto objs = scene(static_cast<int>(state.range(0)));
  std::vector<Eigen::Vector3d> dirs;  // precomputed: only the intersection tests are timed
  for (int c = 0; c < lidar.columns(); ++c)
    for (int b = 0; b < lidar.beams; ++b) dirs.push_back(ray_direction(lidar, b, c));
  for (auto _ : state) {
    int hits = 0;
    for (const auto& d : dirs) {
      double best = 1e300;
      for (const auto& o : objs)
        if (auto t = intersect(o, Eigen::Vector3d::Zero(), d, lidar.max_range)) best = std::min(best, *t);
      hits += best < 1e300;
    }
    benchmark::DoNotOptimize(hits);
  }
}
BENCHMARK(BM_CastBruteForce)->Arg(50)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_DemoFrame(benchmark::State& state) {
  const Simulator sim(default_scenario(), 7);
  int f = 0;
  for (auto _ : state) {
    const SimFrame fr = sim.frame(f++ % sim.num_frames(), state.range(0) != 0);
    benchmark::DoNotOptimize(fr.labels.data());
  }
}
BENCHMARK(BM_DemoFrame)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
