// nuScenes database loading at the size of v1.0-trainval's sample_annotation.json
// (1.2 million records, pretty-printed one value per line as the devkit files are).
// The database is generated once into a temporary folder (850 scenes x 40 samples,
// 6 sample_data keyframes per sample, 60 000 instances). Baseline: reading the same
// bytes without parsing. Peak RSS is the process high-water mark after the loads
// (the generator streams, so it stays far below the loader's).
#include "mot3d/eval/nuscenes.hpp"
#include "mot3d/io/nuscenes_db.hpp"
#include "mot3d/io/nuscenes_submission.hpp"

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdio>
#include <vector>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

constexpr int kScenes = 850, kSamplesPerScene = 40, kAnnotations = 1200000, kInstances = 60000;
constexpr int kChannels = 6;  // LIDAR_TOP + 5 others, keyframes only

std::string token(std::uint64_t kind, std::uint64_t i) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(kind * 0x9E3779B97F4A7C15ull),
                static_cast<unsigned long long>(i * 0xD6E8FEB86659FD93ull + kind));
  return buf;
}

// Writes `[`, records separated by ",\n", `]` with one value per line.
struct Table {
  std::ofstream out;
  bool first = true;
  explicit Table(const fs::path& p) : out(p) { out << "[\n"; }
  void begin() { out << (first ? "{\n" : ",\n{\n"); first = false; }
  void end() { out << "}"; }
  ~Table() { out << "\n]\n"; }
};

void field(std::ofstream& o, const char* k, const std::string& v, bool last = false) {
  o << '"' << k << "\": \"" << v << '"' << (last ? "\n" : ",\n");
}
void number(std::ofstream& o, const char* k, double v, bool last = false) {
  o << '"' << k << "\": " << v << (last ? "\n" : ",\n");
}
void array(std::ofstream& o, const char* k, std::initializer_list<double> v, bool last = false) {
  o << '"' << k << "\": [\n";
  std::size_t i = 0;
  for (double x : v) o << x << (++i < v.size() ? ",\n" : "\n");
  o << ']' << (last ? "\n" : ",\n");
}

std::string generate() {
  const fs::path dir = fs::temp_directory_path() / ("mot3d_nuscenes_bench_" + std::to_string(::getpid()));
  const fs::path v = dir / "v1.0-bench";
  fs::create_directories(v);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  {
    Table t(v / "log.json");
    t.begin();
    field(t.out, "token", token(6, 0));
    field(t.out, "location", "boston-seaport", true);
    t.end();
  }
  {
    Table t(v / "category.json");
    for (int c = 0; c < 23; ++c) {
      t.begin();
      field(t.out, "token", token(1, c));
      field(t.out, "name", c == 0 ? "vehicle.car" : "category." + std::to_string(c));
      field(t.out, "description", "", true);
      t.end();
    }
  }
  {
    Table t(v / "attribute.json");
    for (int a = 0; a < 8; ++a) {
      t.begin();
      field(t.out, "token", token(2, a));
      field(t.out, "name", "attribute." + std::to_string(a));
      field(t.out, "description", "", true);
      t.end();
    }
  }
  {
    Table t(v / "visibility.json");
    for (int i = 1; i <= 4; ++i) {
      t.begin();
      field(t.out, "token", std::to_string(i));
      field(t.out, "level", "v" + std::to_string(i));
      field(t.out, "description", "", true);
      t.end();
    }
  }
  {
    Table s(v / "sensor.json"), c(v / "calibrated_sensor.json");
    for (int i = 0; i < kChannels; ++i) {
      s.begin();
      field(s.out, "token", token(3, i));
      field(s.out, "channel", i == 0 ? "LIDAR_TOP" : "CAM_" + std::to_string(i));
      field(s.out, "modality", i == 0 ? "lidar" : "camera", true);
      s.end();
      c.begin();
      field(c.out, "token", token(4, i));
      field(c.out, "sensor_token", token(3, i));
      array(c.out, "translation", {0.9, 0.0, 1.8});
      array(c.out, "rotation", {1, 0, 0, 0});
      c.out << "\"camera_intrinsic\": []\n";
      c.end();
    }
  }
  const int samples = kScenes * kSamplesPerScene;
  {
    Table sc(v / "scene.json"), sm(v / "sample.json"), sd(v / "sample_data.json"), ep(v / "ego_pose.json");
    for (int s = 0; s < kScenes; ++s) {
      sc.begin();
      field(sc.out, "token", token(5, s));
      field(sc.out, "log_token", token(6, 0));
      number(sc.out, "nbr_samples", kSamplesPerScene);
      field(sc.out, "first_sample_token", token(7, s * kSamplesPerScene));
      field(sc.out, "last_sample_token", token(7, s * kSamplesPerScene + kSamplesPerScene - 1));
      field(sc.out, "name", "scene-" + std::to_string(s));
      field(sc.out, "description", "", true);
      sc.end();
      for (int k = 0; k < kSamplesPerScene; ++k) {
        const int i = s * kSamplesPerScene + k;
        const long long ts = 1530000000000000LL + 1000000LL * 100 * s + 500000LL * k;
        sm.begin();
        field(sm.out, "token", token(7, i));
        sm.out << "\"timestamp\": " << ts << ",\n";
        field(sm.out, "prev", k == 0 ? "" : token(7, i - 1));
        field(sm.out, "next", k + 1 == kSamplesPerScene ? "" : token(7, i + 1));
        field(sm.out, "scene_token", token(5, s), true);
        sm.end();
        for (int ch = 0; ch < kChannels; ++ch) {
          const int d = i * kChannels + ch;
          sd.begin();
          field(sd.out, "token", token(8, d));
          field(sd.out, "sample_token", token(7, i));
          field(sd.out, "ego_pose_token", token(9, d));
          field(sd.out, "calibrated_sensor_token", token(4, ch));
          sd.out << "\"timestamp\": " << ts + ch << ",\n";
          field(sd.out, "fileformat", ch == 0 ? "pcd" : "jpg");
          sd.out << "\"is_key_frame\": true,\n\"height\": 0,\n\"width\": 0,\n";
          field(sd.out, "filename", "samples/CH" + std::to_string(ch) + "/" + token(8, d) + ".bin");
          field(sd.out, "prev", "");
          field(sd.out, "next", "", true);
          sd.end();
          ep.begin();
          field(ep.out, "token", token(9, d));
          ep.out << "\"timestamp\": " << ts + ch << ",\n";
          array(ep.out, "rotation", {1, 0, 0, 0});
          array(ep.out, "translation", {400 + 10 * u(rng), 1100 + 10 * u(rng), 0}, true);
          ep.end();
        }
      }
    }
  }
  {
    Table in(v / "instance.json");
    for (int i = 0; i < kInstances; ++i) {
      in.begin();
      field(in.out, "token", token(10, i));
      field(in.out, "category_token", token(1, i % 23));
      number(in.out, "nbr_annotations", kAnnotations / kInstances);
      field(in.out, "first_annotation_token", token(11, i));
      field(in.out, "last_annotation_token", token(11, i), true);
      in.end();
    }
  }
  {
    Table a(v / "sample_annotation.json");
    a.out.precision(10);
    const int per_instance = kAnnotations / kInstances;  // 20 consecutive samples each
    for (int n = 0; n < kAnnotations; ++n) {
      const int inst = n / per_instance, k = n % per_instance;
      const int sample = (inst * 7919 % (samples - per_instance)) + k;
      a.begin();
      field(a.out, "token", token(12, n));
      field(a.out, "sample_token", token(7, sample));
      field(a.out, "instance_token", token(10, inst));
      field(a.out, "visibility_token", std::to_string(1 + n % 4));
      a.out << "\"attribute_tokens\": [\n\"" << token(2, n % 8) << "\"\n],\n";
      array(a.out, "translation", {400 + 100 * u(rng), 1100 + 100 * u(rng), 1 + u(rng)});
      array(a.out, "size", {1.9, 4.6, 1.7});
      const double yaw = 6 * u(rng) - 3;
      array(a.out, "rotation", {std::cos(yaw / 2), 0.0, 0.0, std::sin(yaw / 2)});
      field(a.out, "prev", k == 0 ? "" : token(12, n - 1));
      field(a.out, "next", k + 1 == per_instance ? "" : token(12, n + 1));
      number(a.out, "num_lidar_pts", n % 50);
      number(a.out, "num_radar_pts", n % 3, true);
      a.end();
    }
  }
  return dir.string();
}

const std::string& database() {
  static const std::string dir = generate();
  return dir;
}

double peak_rss_mb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;
}

void BM_ReadAnnotationBytes(benchmark::State& state) {
  const std::string path = database() + "/v1.0-bench/sample_annotation.json";
  std::vector<char> buf(1 << 20);
  std::size_t total = 0;
  for (auto _ : state) {
    std::ifstream in(path, std::ios::binary);
    total = 0;
    while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0)
      total += static_cast<std::size_t>(in.gcount());
  }
  state.counters["MB"] = static_cast<double>(total) / 1e6;
}

void BM_LoadDatabase(benchmark::State& state) {
  const std::string dir = database();
  std::size_t anns = 0;
  for (auto _ : state) {
    const auto db = mot3d::io::nuscenes::load_database(dir, "v1.0-bench");
    anns = db.annotations.size();
    benchmark::DoNotOptimize(anns);
  }
  state.counters["annotations"] = static_cast<double>(anns);
  state.counters["peak_rss_MB"] = peak_rss_mb();
}

// `mot3d eval --format nuscenes` on a synthetic reference case: tables, submission and
// the evaluation (the devkit's TrackingEval.main takes ~3.5 s on `basic`).
const char* kCases[] = {"basic", "dense", "edge", "perfect"};

std::string case_dir(int i) { return std::string(MOT3D_SHARED_DIR) + "/reference/nuscenes_synthetic/" + kCases[i]; }

void BM_EvalCaseEndToEnd(benchmark::State& state) {
  const std::string dir = case_dir(static_cast<int>(state.range(0)));
  if (!fs::exists(dir)) return state.SkipWithError("../shared/reference/nuscenes_synthetic not found");
  for (auto _ : state) {
    const auto db = mot3d::io::nuscenes::load_database(dir, "v1.0-synthetic");
    const auto sub = mot3d::io::nuscenes::read_submission(dir + "/tracking_pred.json", mot3d::io::nuscenes::SubmissionKind::Tracking);
    std::vector<int> scenes;
    for (std::size_t i = 0; i < db.scenes.size(); ++i) scenes.push_back(static_cast<int>(i));
    benchmark::DoNotOptimize(mot3d::eval::nuscenes::evaluate_tracking(db, sub, scenes));
  }
  state.SetLabel(kCases[state.range(0)]);
}

void BM_EvalCaseOnly(benchmark::State& state) {
  const std::string dir = case_dir(static_cast<int>(state.range(0)));
  if (!fs::exists(dir)) return state.SkipWithError("../shared/reference/nuscenes_synthetic not found");
  const auto db = mot3d::io::nuscenes::load_database(dir, "v1.0-synthetic");
  const auto sub = mot3d::io::nuscenes::read_submission(dir + "/tracking_pred.json", mot3d::io::nuscenes::SubmissionKind::Tracking);
  std::vector<int> scenes;
  for (std::size_t i = 0; i < db.scenes.size(); ++i) scenes.push_back(static_cast<int>(i));
  for (auto _ : state) benchmark::DoNotOptimize(mot3d::eval::nuscenes::evaluate_tracking(db, sub, scenes));
  state.SetLabel(kCases[state.range(0)]);
}

BENCHMARK(BM_EvalCaseEndToEnd)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_EvalCaseOnly)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_ReadAnnotationBytes)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_LoadDatabase)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3);

struct Cleanup {
  ~Cleanup() {
    std::error_code ec;
    const fs::path dir = fs::temp_directory_path() / ("mot3d_nuscenes_bench_" + std::to_string(::getpid()));
    fs::remove_all(dir, ec);
  }
} cleanup;

}  // namespace

BENCHMARK_MAIN();
