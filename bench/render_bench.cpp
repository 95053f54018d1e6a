// Per-frame cost of the headless renderer at 1280x720 with ~120,000 points, 50 tracks
// with 1/2/3-sigma ellipses and labels (default style: bird's-eye + chase view, HUD),
// split into scene building, render, read-back and encoding. Every benchmark runs single
// frames, repeated; read the *_median rows.
//   build-viewer/bench/render_bench --benchmark_filter=. (about 30 s)
#include "mot3d/viewer/encode.hpp"
#include "mot3d/viewer/frame_sink.hpp"
#include "mot3d/viewer/renderer.hpp"
#include "mot3d/viewer/scene.hpp"
#include "render_scene.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>

namespace {

using namespace mot3d;
using namespace mot3d::viewer;

constexpr int kW = 1280, kH = 720;
using bench::kGroundZ;
using bench::scene;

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

// Raw RGB into ffmpeg (libx264, the style's preset): the pipe blocks when ffmpeg falls
// behind, so over many frames this is ffmpeg's throughput as seen by the renderer.
void BM_EncodeVideoPipe(benchmark::State& st) {
  auto& f = fixture();
  const Image img = f.renderer.read_back();
  const std::string path = std::filesystem::temp_directory_path() / "mot3d_render_bench.mp4";
  VideoOptions vo;
  vo.preset = f.style.encode.video_preset;
  vo.crf = f.style.encode.video_crf;
  VideoWriter video(path, kW, kH, vo);
  for (auto _ : st) video.write(img);
  video.close();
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
BENCHMARK(BM_EncodeVideoPipe)->Unit(benchmark::kMillisecond)->Iterations(60)->Repetitions(3)->ReportAggregatesOnly(true);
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
