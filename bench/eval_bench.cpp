// Time to evaluate one class at one IoU over the 10 KITTI train sequences (AB3DMOT
// reference tracks), as `mot3d eval` does it. Needs ../shared; skipped otherwise.
#include "mot3d/eval.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

namespace {

const std::string kShared = MOT3D_SHARED_DIR;

mot3d::eval::KittiEvalRequest request(mot3d::Category c) {
  mot3d::eval::KittiEvalRequest r;
  r.gt_dir = kShared + "/data/kitti/label_02";
  r.results_dir = kShared + "/reference/kitti_train/tracks/ab3dmot";
  r.seqmap = kShared + "/reference/kitti_train/seqmap.train";
  r.categories = {c};
  r.iou_threshold = 0.25;
  return r;
}

bool have_data(benchmark::State& state) {
  if (std::filesystem::exists(kShared + "/reference/kitti_train/seqmap.train")) return true;
  state.SkipWithError("shared KITTI data not found (../shared)");
  return false;
}

// Everything the CLI does: read 20 files, 42 CLEAR passes, HOTA twice.
void BM_EvalKittiEndToEnd(benchmark::State& state) {
  if (!have_data(state)) return;
  const auto c = static_cast<mot3d::Category>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(mot3d::eval::evaluate_kitti(request(c)));
  state.SetLabel(mot3d::to_string(c));
}

// Evaluation only, files already in memory.
void BM_EvalClassInMemory(benchmark::State& state) {
  if (!have_data(state)) return;
  const auto c = static_cast<mot3d::Category>(state.range(0));
  const auto data = mot3d::eval::load_kitti_sequences(request(c), nullptr);
  mot3d::eval::EvalOptions o;
  o.category = c;
  o.iou_threshold = 0.25;
  for (auto _ : state) benchmark::DoNotOptimize(mot3d::eval::evaluate_class(data, o));
  state.SetLabel(mot3d::to_string(c));
}

}  // namespace

BENCHMARK(BM_EvalKittiEndToEnd)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_EvalClassInMemory)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_MAIN();
