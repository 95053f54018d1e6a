// Per-frame cost of the headless renderer at 1280x720 with ~120,000 points, 50 tracks
// with 1/2/3-sigma ellipses and labels (default style: bird's-eye + chase view, HUD),
// split into scene building, render, read-back and encoding. Every benchmark runs single
// frames, repeated; read the *_median rows.
//   build/bench/render_bench --benchmark_enable_random_interleaving=true (about 60 s)
#include "ffmpeg_pipe_baseline.hpp"
#include "mot3d/viewer/encode.hpp"
#include "mot3d/viewer/frame_sink.hpp"
#include "mot3d/viewer/renderer.hpp"
#include "mot3d/viewer/scene.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sys/resource.h>

namespace {

using namespace mot3d;
using namespace mot3d::viewer;

constexpr int kW = 1280, kH = 720;
constexpr double kGroundZ = -1.73;

// A 64-beam spinning LiDAR 1.73 m above a flat road inside a 40 m cylinder of "walls":
// 64 x 1875 = 120,000 returns, like one HDL-64 frame.
std::shared_ptr<io::PointCloud> synthetic_cloud() {
  auto c = std::make_shared<io::PointCloud>();
  c->has_intensity = true;
  for (int beam = 0; beam < 64; ++beam) {
    const double elev = (-24.8 + 26.8 * beam / 63.0) * M_PI / 180.0;
    for (int k = 0; k < 1875; ++k) {
      const double az = 2 * M_PI * k / 1875;
      double r = elev < 0 ? -kGroundZ / std::tan(-elev) : 1e9;
      const double wall = 40 + 5 * std::sin(3 * az);
      if (r > wall) r = wall;
      c->push_back(static_cast<float>(r * std::cos(az)), static_cast<float>(r * std::sin(az)),
                   static_cast<float>(r * std::tan(elev)), static_cast<float>((beam * 7 + k) % 100) / 100.0f);
    }
  }
  return c;
}

FrameInput scene() {
  FrameInput in;
  in.frame = 42;
  in.time = 4.2;
  in.points = synthetic_cloud();
  for (int i = 0; i < 50; ++i) {
    TrackReport t;
    t.id = i;
    t.category = i % 5 == 0 ? Category::Pedestrian : Category::Car;
    const double a = 0.7 * i, r = 6 + 0.6 * i;
    t.box = {r * std::cos(a), r * std::sin(a), kGroundZ + 0.8, 4.2, 1.8, 1.6, a};
    t.confidence = (i % 10) / 9.0;
    t.high_confidence = t.confidence >= 0.45;
    t.reported = true;
    t.predicted_xy = {t.box.x + 0.8 * std::cos(a), t.box.y + 0.8 * std::sin(a)};
    t.predicted_cov_xy << 0.4 + 0.01 * i, 0.05, 0.05, 0.2;
    in.tracks.push_back(t);
    Detection d;
    d.box = t.box;
    d.box.x += 0.3;
    in.detections.push_back(d);
  }
  return in;
}

struct Fixture {
  Style style;
  FrameInput in = scene();
  TrailBook trails{30};
  Renderer renderer{kW, kH};
  FrameDrawing drawing;
  Fixture() {
    style.ground_z_m = kGroundZ;
    for (int f = 0; f < 30; ++f) {  // trails of 30 frames
      FrameInput past = in;
      for (auto& t : past.tracks) t.box.x -= 0.1 * (30 - f);
      past.frame = f;
      trails.update(past, style);
    }
    drawing = build_frame(in, trails, in.ego, kGroundZ, style, kW, kH);
    renderer.draw(drawing);  // the first draw compiles the shaders (~0.3 s): not measured
  }
};

double process_and_children_cpu_s() {
  double s = 0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    getrusage(who, &u);
    s += u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }
  return s;
}

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_BuildScene(benchmark::State& st) {
  auto& f = fixture();
  for (auto _ : st) benchmark::DoNotOptimize(build_frame(f.in, f.trails, f.in.ego, kGroundZ, f.style, kW, kH));
}

void BM_Render(benchmark::State& st) {
  auto& f = fixture();
  for (auto _ : st) f.renderer.draw(f.drawing);
}

void BM_ReadBack(benchmark::State& st) {
  auto& f = fixture();
  for (auto _ : st) benchmark::DoNotOptimize(f.renderer.read_back());
}

void BM_EncodePng(benchmark::State& st) {
  auto& f = fixture();
  const Image img = f.renderer.read_back();
  std::size_t bytes = 0;
  for (auto _ : st) bytes = encode_png(img, static_cast<int>(st.range(0))).size();
  st.counters["kB"] = bytes / 1024.0;
}

// One 30-frame MP4 of the rendered frame, start to finish (open, 30 writes, close), x264
// with the style's preset and crf. Arg 0: the ffmpeg program on a pipe (the baseline);
// Arg 1: VideoWriter, in-process libavcodec/libavformat. Counters per frame: wall time
// (what FrameSink's worker waits) and CPU time of this process and its children (the
// encoder's threads or the ffmpeg process), so both sides pay for the conversion and x264.
void BM_EncodeVideo(benchmark::State& st) {
  auto& f = fixture();
  const Image img = f.renderer.read_back();
  const std::string path = std::filesystem::temp_directory_path() / "mot3d_render_bench.mp4";
  constexpr int kFrames = 30;
  const bool in_process = st.range(0) == 1;
  if (!in_process && std::system("command -v ffmpeg > /dev/null 2>&1") != 0) {
    st.SkipWithError("the ffmpeg program is not installed: no baseline");
    return;
  }
  double wall_s = 0, cpu_s = 0;
  for (auto _ : st) {
    const double cpu0 = process_and_children_cpu_s();
    const auto t0 = std::chrono::steady_clock::now();
    if (in_process) {
      VideoOptions vo;
      vo.preset = f.style.encode.video_preset;
      vo.crf = f.style.encode.video_crf;
      VideoWriter video(path, kW, kH, vo);
      for (int i = 0; i < kFrames; ++i) video.write(img);
      video.close();
    } else {
      mot3d::bench::FfmpegPipe pipe(path, kW, kH, 10, f.style.encode.video_preset, f.style.encode.video_crf);
      for (int i = 0; i < kFrames; ++i) pipe.write(img.rgb);
      pipe.close();
    }
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu_s += process_and_children_cpu_s() - cpu0;
  }
  const double frames = static_cast<double>(st.iterations()) * kFrames;
  st.counters["wall_ms_per_frame"] = 1e3 * wall_s / frames;
  st.counters["cpu_ms_per_frame"] = 1e3 * cpu_s / frames;
  st.counters["kB"] = static_cast<double>(std::filesystem::file_size(path)) / 1024.0;
  std::filesystem::remove(path);
}

// What `mot3d render` does per frame: build, draw, read back and hand the image to a
// FrameSink, synchronous (encode on this thread, the default on < 4 cores) or
// asynchronous (a worker encodes the previous frame). Time per frame over 30-frame runs.
void frame_loop(benchmark::State& st, bool png, bool video, bool async) {
  auto& f = fixture();
  const std::string dir = std::filesystem::temp_directory_path() / "mot3d_render_bench_frames";
  std::filesystem::create_directories(dir);
  std::unique_ptr<VideoWriter> vw;
  if (video) {
    VideoOptions vo;
    vo.preset = f.style.encode.video_preset;
    vo.crf = f.style.encode.video_crf;
    vw = std::make_unique<VideoWriter>(dir + "/bench.mp4", kW, kH, vo);
  }
  {
    FrameSink sink(png ? dir : "", f.style.encode.png_compression, vw.get(), async);
    std::int64_t frame = 0;
    for (auto _ : st) {
      const FrameDrawing d = build_frame(f.in, f.trails, f.in.ego, kGroundZ, f.style, kW, kH);
      f.renderer.draw(d);
      sink.push(frame++ % 30, f.renderer.read_back());
    }
    sink.finish();
  }
  if (vw) vw->close();
  std::filesystem::remove_all(dir);
}
void BM_FramePng(benchmark::State& st) { frame_loop(st, true, false, st.range(0)); }
void BM_FrameVideo(benchmark::State& st) { frame_loop(st, false, true, st.range(0)); }
void BM_FramePngAndVideo(benchmark::State& st) { frame_loop(st, true, true, st.range(0)); }

}  // namespace

BENCHMARK(BM_BuildScene)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK(BM_Render)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK(BM_ReadBack)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK(BM_EncodePng)->Arg(0)->Arg(1)->Arg(6)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(15)->ReportAggregatesOnly(true);
// Arg: 0 the ffmpeg program on a pipe (baseline), 1 in-process FFmpeg libraries.
BENCHMARK(BM_EncodeVideo)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(9)->ReportAggregatesOnly(true);
// Arg: 0 synchronous, 1 asynchronous encoding.
BENCHMARK(BM_FramePng)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(30)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_FrameVideo)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(30)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_FramePngAndVideo)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(30)->Repetitions(5)->ReportAggregatesOnly(true);

int main(int argc, char** argv) {
  ::unsetenv("DISPLAY");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
