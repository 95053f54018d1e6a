// Robustness soak and large-but-legal inputs.
// * Soak: 100,000 frames of 100 objects with churn (births, deaths, occlusions) through
//   one Tracker; resident memory (VmRSS) is sampled every 10,000 frames and must stay flat.
// * Limits: a ~200 MB detection file and a 10 M-point cloud (.bin and binary PCD) read
//   with time and peak resident memory (VmHWM, reset before each read).
// Run: build/bench/soak_bench (MOT3D_SOAK_FRAMES overrides the frame count).
#include "mot3d/io/kitti.hpp"
#include "mot3d/pointcloud/pointcloud.hpp"
#include "mot3d/tracker.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

using namespace mot3d;

namespace {

// kB from /proc/self/status ("VmRSS", "VmHWM").
double status_mb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string k;
  double kb = 0;
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) {
      std::sscanf(line.c_str() + std::string(key).size() + 1, "%lf", &kb);
      return kb / 1024.0;
    }
  return 0;
}

void reset_peak() { std::ofstream("/proc/self/clear_refs") << "5"; }

struct Object {
  double x, y, vx, vy;
  int death;  // frame at which it leaves
  Category c;
};

Object spawn(std::mt19937& rng, int frame) {
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> life(30, 600);  // 3 .. 60 s at 10 Hz
  const double r = 5 + 70 * u(rng), a = 6.283185307 * u(rng), speed = 15 * u(rng);
  Object o{r * std::cos(a), r * std::sin(a), speed * std::cos(a + 1.5), speed * std::sin(a + 1.5),
           frame + life(rng), u(rng) < 0.7 ? Category::Car : (u(rng) < 0.5 ? Category::Pedestrian : Category::Cyclist)};
  return o;
}

void BM_Soak(benchmark::State& state) {
  const char* env = std::getenv("MOT3D_SOAK_FRAMES");
  const int frames = env ? std::atoi(env) : 100000;
  const int n = 100;
  for (auto _ : state) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    std::normal_distribution<double> noise(0, 0.1);
    std::vector<Object> objects;
    for (int i = 0; i < n; ++i) objects.push_back(spawn(rng, 0));
    Tracker tracker;
    std::vector<Detection> dets;
    std::printf("\n%10s %10s %8s %8s\n", "frame", "RSS_MB", "tracks", "ms/frame");
    auto t_block = std::chrono::steady_clock::now();
    double first_rss = 0, max_rss = 0;
    for (int f = 0; f < frames; ++f) {
      dets.clear();
      for (auto& o : objects) {
        if (f >= o.death) o = spawn(rng, f);  // death and birth
        o.x += 0.1 * o.vx;
        o.y += 0.1 * o.vy;
        if (u(rng) < 0.15) continue;  // occluded this frame
        Detection d;
        d.category = o.c;
        const bool car = o.c == Category::Car;
        d.box = {o.x + noise(rng), o.y + noise(rng), 0.8, car ? 4.2 : 0.8, car ? 1.8 : 0.7, car ? 1.6 : 1.7,
                 std::atan2(o.vy, o.vx)};
        d.score = 0.5 + 0.5 * u(rng);
        dets.push_back(d);
      }
      for (int k = 0; k < 5; ++k) {  // clutter
        Detection d;
        d.category = Category::Car;
        d.box = {150 * u(rng) - 75, 150 * u(rng) - 75, 0.8, 4, 1.8, 1.6, 0};
        d.score = 0.3 * u(rng);
        dets.push_back(d);
      }
      benchmark::DoNotOptimize(tracker.step(f, f * 0.1, dets));
      if ((f + 1) % 10000 == 0) {
        const auto now = std::chrono::steady_clock::now();
        const double ms = std::chrono::duration<double, std::milli>(now - t_block).count() / 10000;
        t_block = now;
        const double rss = status_mb("VmRSS:");
        if (first_rss == 0) first_rss = rss;
        max_rss = std::max(max_rss, rss);
        std::printf("%10d %10.1f %8zu %8.3f\n", f + 1, rss, tracker.size(), ms);
        std::fflush(stdout);
      }
    }
    state.counters["rss_first_MB"] = first_rss;
    state.counters["rss_max_MB"] = max_rss;
    state.counters["rss_growth_MB"] = max_rss - first_rss;
  }
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("mot3d_soak_" + std::to_string(::getpid()) + name)).string();
}

void BM_Read200MBDetections(benchmark::State& state) {
  const std::string path = temp_path("_det.txt");
  {
    std::ofstream f(path);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    char line[256];
    std::size_t bytes = 0;
    for (int frame = 0; bytes < 200u * 1000 * 1000; ++frame)
      for (int k = 0; k < 100; ++k) {
        const int len = std::snprintf(line, sizeof line,
                                      "%d,2,%.4f,%.4f,%.4f,%.4f,%.4f,1.5,1.6,3.9,%.4f,1.6,%.4f,%.4f,%.4f\n", frame,
                                      1000 * u(rng), 300 * u(rng), 1000 * u(rng), 300 * u(rng), u(rng),
                                      40 * u(rng) - 20, 60 * u(rng), 3 * u(rng), 3 * u(rng));
        f.write(line, len);
        bytes += static_cast<std::size_t>(len);
      }
  }
  const double file_mb = std::filesystem::file_size(path) / 1e6;
  std::size_t n = 0;
  double peak = 0;
  for (auto _ : state) {
    reset_peak();
    const double before = status_mb("VmRSS:");
    n = io::read_kitti_detections(path).size();
    peak = status_mb("VmHWM:") - before;
  }
  std::filesystem::remove(path);
  state.counters["file_MB"] = file_mb;
  state.counters["detections"] = static_cast<double>(n);
  state.counters["peak_extra_MB"] = peak;
}

void BM_Read10MPointCloud(benchmark::State& state, bool pcd) {
  const std::string path = temp_path(pcd ? "_cloud.pcd" : "_cloud.bin");
  {
    pointcloud::PointCloud c;
    c.reserve(10'000'000);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-80, 80);
    for (int i = 0; i < 10'000'000; ++i) c.push_back(u(rng), u(rng), u(rng) / 20, 0.5f);
    if (pcd)
      pointcloud::write_pcd(path, c, pointcloud::PcdEncoding::Binary);
    else
      pointcloud::write_kitti_bin(path, c);
  }
  std::size_t n = 0;
  double peak = 0;
  for (auto _ : state) {
    reset_peak();
    const double before = status_mb("VmRSS:");
    n = pointcloud::read_point_cloud(path).size();
    peak = status_mb("VmHWM:") - before;
  }
  state.counters["file_MB"] = std::filesystem::file_size(path) / 1e6;
  std::filesystem::remove(path);
  state.counters["points"] = static_cast<double>(n);
  state.counters["peak_extra_MB"] = peak;
}

}  // namespace

BENCHMARK(BM_Soak)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Read200MBDetections)->Iterations(1)->Repetitions(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Read10MPointCloud, kitti_bin, false)->Iterations(1)->Repetitions(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Read10MPointCloud, pcd_binary, true)->Iterations(1)->Repetitions(3)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
