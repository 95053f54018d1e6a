// Per-frame cost of the headless renderer at 1280x720 with ~120,000 points, 50 tracks
// with 1/2/3-sigma ellipses and labels (default style: bird's-eye + chase view, HUD),
// split into scene building, render, read-back and encoding. Every benchmark runs single
// frames, repeated; read the *_median rows.
//   build/bench/render_bench --benchmark_enable_random_interleaving=true (about 60 s)
#include "ffmpeg_pipe_baseline.hpp"
#include "mot3d/media/encode.hpp"
#include "mot3d/media/frame_sink.hpp"
#include "mot3d/viewer/renderer.hpp"
#include "mot3d/scene/scene.hpp"
#include "render_scene.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <vector>
#include <sys/resource.h>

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

// One 40-frame MP4 of the rendered frame, start to finish, x264 with the style's preset
// and crf. Arg 0: the ffmpeg program on a pipe (the baseline); Arg 1: VideoWriter,
// in-process libavcodec/libavformat. Counters: open_ms (start the encoder), write_ms
// (median write() of frames 10..39: what FrameSink's worker waits per frame once the
// encoder's pipeline is full), close_ms (flush + faststart rewrite), wall_ms_per_frame
// (all of it / 40) and cpu_ms_per_frame (CPU of this process and its children: the
// encoder threads or the ffmpeg process, so both sides pay for conversion and x264).
void BM_EncodeVideo(benchmark::State& st) {
  auto& f = fixture();
  const Image img = f.renderer.read_back();
  const std::string path = std::filesystem::temp_directory_path() / "mot3d_render_bench.mp4";
  constexpr int kFrames = 40, kSteady = 10;
  const bool in_process = st.range(0) == 1;
  if (!in_process && std::system("command -v ffmpeg > /dev/null 2>&1") != 0) {
    st.SkipWithError("the ffmpeg program is not installed: no baseline");
    return;
  }
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  double open_ms = 0, close_ms = 0, wall_ms = 0, cpu_s = 0;
  std::vector<double> writes;
  for (auto _ : st) {
    const double cpu0 = process_and_children_cpu_s();
    const auto t0 = Clock::now();
    std::unique_ptr<VideoWriter> video;
    std::unique_ptr<mot3d::bench::FfmpegPipe> pipe;
    if (in_process) {
      VideoOptions vo;
      vo.preset = f.style.encode.video_preset;
      vo.crf = f.style.encode.video_crf;
      video = std::make_unique<VideoWriter>(path, kW, kH, vo);
    } else {
      pipe = std::make_unique<mot3d::bench::FfmpegPipe>(path, kW, kH, 10, f.style.encode.video_preset,
                                                         f.style.encode.video_crf);
    }
    const auto t1 = Clock::now();
    for (int i = 0; i < kFrames; ++i) {
      const auto w0 = Clock::now();
      if (video) video->write(img);
      else pipe->write(img.rgb);
      if (i >= kSteady) writes.push_back(ms(w0, Clock::now()));
    }
    const auto t2 = Clock::now();
    if (video) video->close();
    else pipe->close();
    const auto t3 = Clock::now();
    open_ms += ms(t0, t1);
    close_ms += ms(t2, t3);
    wall_ms += ms(t0, t3);
    cpu_s += process_and_children_cpu_s() - cpu0;
  }
  const double n = static_cast<double>(st.iterations());
  std::nth_element(writes.begin(), writes.begin() + writes.size() / 2, writes.end());
  st.counters["open_ms"] = open_ms / n;
  st.counters["write_ms"] = writes[writes.size() / 2];
  st.counters["close_ms"] = close_ms / n;
  st.counters["wall_ms_per_frame"] = wall_ms / n / kFrames;
  st.counters["cpu_ms_per_frame"] = 1e3 * cpu_s / n / kFrames;
  st.counters["kB"] = static_cast<double>(std::filesystem::file_size(path)) / 1024.0;
  std::filesystem::remove(path);
}

// What `mot3d render` does per frame: build, draw, read back and hand the image to a
// FrameSink, synchronous (encode on this thread) or asynchronous (a worker encodes the
// previous frame: the default). Time per frame over 30-frame runs. Video: `pipe` feeds
// the ffmpeg program (baseline), otherwise VideoWriter.
void frame_loop(benchmark::State& st, bool png, bool video, bool async, bool pipe = false) {
  auto& f = fixture();
  const std::string dir = std::filesystem::temp_directory_path() / "mot3d_render_bench_frames";
  std::filesystem::create_directories(dir);
  std::unique_ptr<VideoWriter> vw;
  std::unique_ptr<mot3d::bench::FfmpegPipe> pw;
  FrameSink::VideoInput to_video;
  if (video && pipe) {
    if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) {
      st.SkipWithError("the ffmpeg program is not installed: no baseline");
      return;
    }
    pw = std::make_unique<mot3d::bench::FfmpegPipe>(dir + "/bench.mp4", kW, kH, 10, f.style.encode.video_preset,
                                                     f.style.encode.video_crf);
    to_video = [&pw](const Image& img) { pw->write(img.rgb); };
  } else if (video) {
    VideoOptions vo;
    vo.preset = f.style.encode.video_preset;
    vo.crf = f.style.encode.video_crf;
    vw = std::make_unique<VideoWriter>(dir + "/bench.mp4", kW, kH, vo);
    to_video = [&vw](const Image& img) { vw->write(img); };
  }
  {
    FrameSink sink(png ? dir : "", f.style.encode.png_compression, to_video, async);
    std::int64_t frame = 0;
    for (auto _ : st) {
      const FrameDrawing d = build_frame(f.in, f.trails, f.in.ego, kGroundZ, f.style, kW, kH);
      f.renderer.draw(d);
      sink.push(frame++ % 30, f.renderer.read_back());
    }
    sink.finish();
  }
  if (vw) vw->close();
  if (pw) pw->close();
  std::filesystem::remove_all(dir);
}
void BM_FramePng(benchmark::State& st) { frame_loop(st, true, false, st.range(0)); }
// Args: async (0/1), video through the ffmpeg program (1, baseline) or in-process (0).
void BM_FrameVideo(benchmark::State& st) { frame_loop(st, false, true, st.range(0), st.range(1)); }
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
BENCHMARK(BM_FrameVideo)->Args({0, 0})->Args({1, 0})->Args({0, 1})->Args({1, 1})->Unit(benchmark::kMillisecond)->Iterations(30)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_FramePngAndVideo)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(30)->Repetitions(5)->ReportAggregatesOnly(true);

int main(int argc, char** argv) {
  ::unsetenv("DISPLAY");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
