// Vector figures through VTK's GL2PS exporter: time and file size of the bird's-eye and the
// chase view of the 120,000-point frame (render_scene.hpp) at 1280x720, points rasterised
// into the page or as vector dots (all 120,000), next to the PNG path (render + read-back
// + PNG encode) of the same view, measured in the same run. Read the *_median rows; the
// `bytes` counter is the file size.
//   build/bench/render_figures_bench (about 1-2 minutes on 2 cores)
#include "mot3d/media/encode.hpp"
#include "mot3d/viewer/renderer.hpp"
#include "render_scene.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <unistd.h>

namespace {

using namespace mot3d;
using namespace mot3d::viewer;

constexpr int kW = 1280, kH = 720;

struct Fixture {
  Renderer renderer{kW, kH};
  FrameDrawing bev, chase;
  std::string dir = (std::filesystem::temp_directory_path() / ("mot3d_figures_bench_" + std::to_string(::getpid()))).string();
  Fixture() {
    std::filesystem::create_directories(dir);
    const FrameInput in = bench::scene();
    Style style;
    style.ground_z_m = bench::kGroundZ;
    TrailBook trails(30);
    trails.update(in, style);
    style.view = ViewMode::Bev;
    bev = build_frame(in, trails, in.ego, bench::kGroundZ, style, kW, kH);
    style.view = ViewMode::Chase;
    chase = build_frame(in, trails, in.ego, bench::kGroundZ, style, kW, kH);
    renderer.draw(bev);  // shader compilation, not measured
  }
  ~Fixture() { std::filesystem::remove_all(dir); }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

const FrameDrawing& view_of(const benchmark::State& st) { return st.range(0) == 0 ? fixture().bev : fixture().chase; }

// range(0): 0 = BEV, 1 = chase; range(1): 0 = points rasterised, 1 = points as vectors.
void BM_Pdf(benchmark::State& st) {
  Fixture& f = fixture();
  VectorOptions o;
  o.points_as_vectors = st.range(1) == 1;
  o.point_budget = 120000;
  const std::string path = f.dir + "/v.pdf";
  for (auto _ : st) {
    f.renderer.draw(view_of(st));
    f.renderer.export_vector(path, VectorFormat::Pdf, o);
  }
  st.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
}

void BM_Svg(benchmark::State& st) {  // SVG always has vector points
  Fixture& f = fixture();
  VectorOptions o;
  o.point_budget = 120000;
  const std::string path = f.dir + "/v.svg";
  for (auto _ : st) {
    f.renderer.draw(view_of(st));
    f.renderer.export_vector(path, VectorFormat::Svg, o);
  }
  st.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
}

void BM_PngBaseline(benchmark::State& st) {
  Fixture& f = fixture();
  std::size_t bytes = 0;
  for (auto _ : st) {
    f.renderer.draw(view_of(st));
    bytes = encode_png(f.renderer.read_back(), 1).size();
  }
  st.counters["bytes"] = static_cast<double>(bytes);
}

}  // namespace

BENCHMARK(BM_PngBaseline)->Args({0, 0})->Args({1, 0})->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Pdf)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Svg)->Args({0, 1})->Args({1, 1})->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);

int main(int argc, char** argv) {
  ::unsetenv("DISPLAY");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
