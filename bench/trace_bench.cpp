// Cost of the association trace: Tracker::step over a whole sequence without a
// FrameTrace*, with one, with one serialised to JSON lines, and written to a file.
// Data: KITTI train sequence 0020, Car (PointRCNN; ../shared), else a synthetic grid
// of 50 cars. Run with --benchmark_repetitions=5 and quote the medians.
#include "mot3d/io/kitti.hpp"
#include "mot3d/io/trace_io.hpp"
#include "mot3d/trace.hpp"
#include "mot3d/tracker.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>
#include <unistd.h>

using namespace mot3d;

namespace {

using Frames = std::vector<std::vector<Detection>>;

Frames synthetic(int n, int frames) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Frames out(static_cast<std::size_t>(frames));
  for (int f = 0; f < frames; ++f)
    for (int i = 0; i < n; ++i) {
      if (u(rng) < 0.05) continue;
      Detection d;
      d.category = Category::Car;
      d.box = {(i % 8) * 12.0 + 1.0 * f + noise(rng), (i / 8) * 8.0 + noise(rng), 0.8, 4.2, 1.8, 1.6, 0.0};
      d.score = 1.0;
      out[static_cast<std::size_t>(f)].push_back(d);
    }
  return out;
}

const Frames& scene(std::string* label) {
  static std::string name;
  static const Frames frames = [] {
    const std::string path = std::string(MOT3D_SHARED_DIR) + "/data/kitti/detection/pointrcnn_Car/0020.txt";
    if (!std::filesystem::exists(path)) {
      name = "synthetic 50 cars x 500 frames";
      return synthetic(50, 500);
    }
    name = "KITTI 0020 Car";
    Frames f;
    for (const auto& d : io::read_kitti_detections(path)) {
      if (static_cast<std::size_t>(d.frame) >= f.size()) f.resize(static_cast<std::size_t>(d.frame) + 1);
      f[static_cast<std::size_t>(d.frame)].push_back(d.detection);
    }
    return f;
  }();
  *label = name;
  return frames;
}

enum class Mode { Off, Record, Serialise, Write };

void BM_Sequence(benchmark::State& state, Mode mode) {
  std::string label;
  const Frames& frames = scene(&label);
  const std::string path = std::filesystem::temp_directory_path() / ("mot3d_trace_bench_" + std::to_string(::getpid()) + ".jsonl");
  std::size_t bytes = 0;
  for (auto _ : state) {
    Tracker tracker(ground_preset());
    FrameTrace trace;
    std::optional<io::TraceWriter> writer;
    if (mode == Mode::Write) writer.emplace(path);
    bytes = 0;
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const auto fi = static_cast<std::int64_t>(f);
      if (mode == Mode::Off) {
        benchmark::DoNotOptimize(tracker.step(fi, f * 0.1, frames[f]));
        continue;
      }
      benchmark::DoNotOptimize(tracker.step(fi, f * 0.1, frames[f], std::nullopt, &trace));
      if (mode == Mode::Serialise) bytes += io::trace_line("0020", trace).size() + 1;
      if (mode == Mode::Write) writer->write("0020", trace);
    }
    if (writer) {
      writer->commit();
      bytes = std::filesystem::file_size(path);
    }
  }
  std::filesystem::remove(path);
  state.SetLabel(label);
  state.counters["frames"] = static_cast<double>(frames.size());
  if (bytes) state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}

}  // namespace

BENCHMARK_CAPTURE(BM_Sequence, trace_off, Mode::Off)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Sequence, trace_recorded, Mode::Record)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Sequence, trace_serialised, Mode::Serialise)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Sequence, trace_written, Mode::Write)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
