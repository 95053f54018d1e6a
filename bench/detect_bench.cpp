// Point-cloud detector and LiDAR odometry: time per frame on a real 120k-point HDL-64 frame
// (../shared/data/lidar_pcd/udacity_data_1) and on simulator frames, the ground filters and
// clusterings against each other, detection recall/precision per class within 40 m on the
// simulator scenes, and the odometry drift on the simulated scenes. Every comparison
// runs in the same process, so ratios are meaningful; quote medians (--benchmark_repetitions).
#include "mot3d/detect/detector.hpp"
#include "mot3d/detect/odometry.hpp"
#include "mot3d/eval/odometry_drift.hpp"
#include "mot3d/io/cloud_files.hpp"
#include "mot3d/pointcloud/interleaved.hpp"
#include "mot3d/sim/scenario_yaml.hpp"
#include "mot3d/sim/simulator.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>

namespace {

using namespace mot3d;

const std::string kUdacity = std::string(MOT3D_SHARED_DIR) + "/data/lidar_pcd/udacity_data_1";


sim::Scenario scenario(const std::string& name) {
  return name.empty() ? sim::default_scenario()
                      : sim::load_scenario(std::string(MOT3D_SOURCE_DIR) + "/examples/scenarios/" + name);
}

const std::vector<pointcloud::PointCloud>& udacity_frames() {
  static const std::vector<pointcloud::PointCloud> frames = [] {
    std::vector<pointcloud::PointCloud> out;
    if (!std::filesystem::exists(kUdacity)) return out;
    for (const auto& [f, path] : io::list_point_cloud_frames(kUdacity)) out.push_back(pointcloud::read_point_cloud(path));
    return out;
  }();
  return frames;
}

const pointcloud::PointCloud& street_frame() {
  static const pointcloud::PointCloud c = [] {
    const auto s = scenario("street_drive.yaml");
    return pointcloud::from_xyzi(sim::Simulator(s, s.seed).frame(30, true).scan.points);
  }();
  return c;
}

// --- Detection per frame --------------------------------------------------------------

void run_detect(benchmark::State& st, const pointcloud::PointCloud& c, const detect::DetectorConfig& cfg) {
  detect::DetectTimings t;
  std::size_t n = 0;
  for (auto _ : st) {
    auto d = detect::detect(c, cfg, &t);
    n = d.size();
    benchmark::DoNotOptimize(d);
  }
  st.counters["points"] = static_cast<double>(c.size());
  st.counters["detections"] = static_cast<double>(n);
  st.counters["pre_ms"] = t.preprocess_ms;
  st.counters["ground_ms"] = t.ground_ms;
  st.counters["cluster_ms"] = t.cluster_ms;
  st.counters["boxes_ms"] = t.boxes_ms;
  st.counters["kept"] = static_cast<double>(t.kept_points);
  st.counters["obstacles"] = static_cast<double>(t.obstacle_points);
  st.counters["clusters"] = static_cast<double>(t.clusters);
}

void BM_Detect_Udacity(benchmark::State& st) {
  if (udacity_frames().empty()) return st.SkipWithError("udacity_data_1 not found under ../shared");
  detect::DetectorConfig cfg = detect::detector_preset_64();
  if (st.range(0) == 1) cfg.cluster.method = detect::ClusterMethod::Euclidean;
  if (st.range(0) == 2) cfg.cluster.threads = 1;
  if (st.range(0) == 3) cfg.cluster.merge_gap_m = 0;
  if (st.range(0) == 4) {  // the stages measured by bench/detect_stages_bench, off
    cfg.cluster.fragment_gap_m = 0;
    cfg.classify.top_cut_margin_m = 0;
    cfg.classify.car_min_top_step_m = 0;
  }
  st.SetLabel(st.range(0) == 1   ? "euclidean clustering"
              : st.range(0) == 2 ? "conditional clustering, 1 thread"
              : st.range(0) == 3 ? "conditional clustering, merge off"
              : st.range(0) == 4 ? "default without fragment merge, top cut, flat-top check"
                                 : "conditional clustering (default, every core)");
  run_detect(st, udacity_frames()[0], cfg);
}
// Wall time is the figure (the clustering's searches run on every core): UseRealTime.
BENCHMARK(BM_Detect_Udacity)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Detect_SimStreet(benchmark::State& st) { run_detect(st, street_frame(), detect::detector_preset_64()); }
BENCHMARK(BM_Detect_SimStreet)->Unit(benchmark::kMillisecond)->UseRealTime();

// --- Ground filters on a sloped, kerbed synthetic road ------------------------------

struct GroundScene {
  pointcloud::PointCloud cloud;
  std::vector<std::uint8_t> is_ground;
};

const GroundScene& sloped_scene() {
  static const GroundScene s = [] {
    GroundScene g;
    auto h = [](double x, double y) { return -1.73 + 0.08 * std::max(0.0, x - 10) + (y < -5 ? 0.15 : 0.0) + 0.03 * std::sin(0.7 * y); };
    for (double x = -40; x <= 40; x += 0.2)
      for (double y = -40; y <= 40; y += 0.2)
        if (std::hypot(x, y) > 2) g.cloud.push_back(float(x), float(y), float(h(x, y)), 0), g.is_ground.push_back(1);
    // Obstacles: cars and people standing on the local ground, on the slope too.
    for (double cx : {-15.0, 6.0, 18.0, 30.0})
      for (double cy : {-8.0, 3.0})
        for (double s = 0; s <= 4.0; s += 0.05)
          for (double z = 0.2; z <= 1.5; z += 0.05) {
            g.cloud.push_back(float(cx + s), float(cy), float(h(cx + s, cy) + z), 0), g.is_ground.push_back(0);
            if (s < 1.8) g.cloud.push_back(float(cx), float(cy + s), float(h(cx, cy + s) + z), 0), g.is_ground.push_back(0);
          }
    return g;
  }();
  return s;
}

void BM_Ground(benchmark::State& st) {
  const GroundScene& s = sloped_scene();
  detect::GroundConfig cfg = detect::detector_preset_64().ground;
  cfg.method = st.range(0) == 0 ? detect::GroundMethod::RansacBands : detect::GroundMethod::Morphological;
  st.SetLabel(st.range(0) == 0 ? "ransac per sector x band" : "progressive morphological");
  std::vector<std::uint8_t> g;
  for (auto _ : st) {
    g = detect::classify_ground(s.cloud, cfg);
    benchmark::DoNotOptimize(g);
  }
  double gt_ground = 0, hit = 0, obst = 0, kept = 0;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (s.is_ground[i]) gt_ground += 1, hit += g[i];
    else obst += 1, kept += !g[i];
  st.counters["points"] = static_cast<double>(s.cloud.size());
  st.counters["ground_recall"] = hit / gt_ground;
  st.counters["obstacle_kept"] = kept / obst;
}
BENCHMARK(BM_Ground)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// --- Recall / precision per class within 40 m on the simulator ------------------------

void BM_RecallPrecision(benchmark::State& st) {
  const char* names[] = {"", "crosswalk.yaml", "street_drive.yaml"};
  const std::string name = names[st.range(0)];
  const bool merge = st.range(1) == 1;  // second argument: the cluster merge on (default) or off
  st.SetLabel((name.empty() ? std::string("intersection") : name) + (merge ? "" : ", cluster merge off"));
  const sim::Scenario s = scenario(name);
  const sim::Simulator sim(s, s.seed);
  std::array<double, kNumCategories> tp{}, gt{}, det{};
  detect::DetectorConfig cfg = detect::detector_preset_64();
  if (!merge) cfg.cluster.merge_gap_m = 0;
  for (auto _ : st) {
    tp = {}, gt = {}, det = {};
    for (int f = 0; f < sim.num_frames(); f += 2) {
      const sim::SimFrame fr = sim.frame(f, true);
      const auto dets = detect::detect(pointcloud::from_xyzi(fr.scan.points), cfg);
      std::vector<bool> used(dets.size(), false);
      for (const auto& d : dets)
        if (std::hypot(d.box.x, d.box.y) <= 40) det[static_cast<std::size_t>(d.category)] += 1;
      for (const auto& o : fr.objects) {
        const auto cat = sim::detected_category(s.actors[static_cast<std::size_t>(o.actor)].type);
        if (!cat || std::hypot(o.box.x, o.box.y) > 40 || o.returned < 10) continue;  // out of reach or hidden
        const auto k = static_cast<std::size_t>(*cat);
        gt[k] += 1;
        const double gate = *cat == Category::Car ? 1.5 : 0.8;  // metres, centre to centre
        for (std::size_t j = 0; j < dets.size(); ++j)
          if (!used[j] && dets[j].category == *cat && std::hypot(dets[j].box.x - o.box.x, dets[j].box.y - o.box.y) < gate) {
            used[j] = true;
            tp[k] += 1;
            break;
          }
      }
    }
  }
  const char* cls[] = {"Car", "Ped", "Cyc"};
  for (int k = 0; k < kNumCategories; ++k) {
    st.counters[std::string(cls[k]) + "_gt"] = gt[static_cast<std::size_t>(k)];
    st.counters[std::string(cls[k]) + "_recall"] = gt[static_cast<std::size_t>(k)] > 0 ? tp[static_cast<std::size_t>(k)] / gt[static_cast<std::size_t>(k)] : 0;
    st.counters[std::string(cls[k]) + "_precision"] = det[static_cast<std::size_t>(k)] > 0 ? tp[static_cast<std::size_t>(k)] / det[static_cast<std::size_t>(k)] : 0;
  }
}
BENCHMARK(BM_RecallPrecision)->ArgsProduct({{0, 1, 2}, {1, 0}})->Iterations(1)->Unit(benchmark::kSecond);

// --- Odometry: time per frame, and drift on the 120 m drive ---------------------------

// 0: NDT (3 m cells, keyframes), 1: GICP (the default: keyframes, the ground at its coarse
// leaf), 2: NDT scan to scan (the setting before keyframes), 3: GICP as before the ground was
// set apart (every point at 1 m voxels).
detect::OdometryConfig odo_config(int method) {
  detect::OdometryConfig c;
  c.method = method == 1 || method == 3 ? detect::OdometryMethod::Gicp : detect::OdometryMethod::Ndt;
  if (method == 2) c.keyframe_distance_m = c.keyframe_angle_deg = 0;
  if (method == 3) {
    c.gicp_voxel_leaf_m = 1.0;
    c.gicp_ground_margin_m = -9.9;  // no point lies that far below the ground: none is set apart
  }
  return c;
}

const char* odo_label(int method) {
  const char* labels[] = {"ndt", "gicp", "ndt, scan to scan", "gicp, 1 m voxels with the ground"};
  return labels[method];
}

void BM_Odometry_Udacity(benchmark::State& st) {
  const auto& frames = udacity_frames();
  if (frames.size() < 2) return st.SkipWithError("udacity_data_1 not found under ../shared");
  st.SetLabel(odo_label(static_cast<int>(st.range(0))));
  const auto cfg = odo_config(static_cast<int>(st.range(0)));
  std::size_t k = 0;
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  for (auto _ : st) {  // one frame pair per iteration, cycling through the sequence
    m = detect::LidarOdometry::register_scans(frames[k % (frames.size() - 1)], frames[k % (frames.size() - 1) + 1], m, cfg);
    benchmark::DoNotOptimize(m);
    ++k;
  }
}
BENCHMARK(BM_Odometry_Udacity)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// Drift on a simulated scene: 0 street_drive (119 m), 1 intersection (brakes to a stop, 8 m),
// 2 occlusion (stands), 3 parking_lot (24 m past rows of cars);
// end_error_m is the last pose's distance from the truth, max_error_m the largest.
void BM_OdometryDrift_Sim(benchmark::State& st) {
  const char* scenes[] = {"street_drive.yaml", "intersection.yaml", "occlusion.yaml", "parking_lot.yaml"};
  const int method = static_cast<int>(st.range(1));
  st.SetLabel(std::string(scenes[st.range(0)]) + ", " + odo_label(method));
  const auto s = scenario(scenes[st.range(0)]);
  const sim::Simulator sim(s, s.seed);
  std::vector<pointcloud::PointCloud> clouds;
  std::vector<EgoPose> truth;
  for (int f = 0; f < sim.num_frames(); ++f) {
    const auto fr = sim.frame(f, true);
    clouds.push_back(pointcloud::from_xyzi(fr.scan.points));
    truth.push_back(fr.ego);
  }
  std::vector<EgoPose> est;
  double seconds = 0;
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    detect::LidarOdometry odo(odo_config(method));
    est.clear();
    for (const auto& c : clouds) est.push_back(detect::to_ego_pose(odo.add_scan(c)));
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  // The estimate starts at the origin, the truth at the scene's start pose: compare in the
  // first pose's frame.
  const EgoPose& a = truth.front();
  const double c = std::cos(a.yaw), sn = std::sin(a.yaw);
  const double tx = c * (truth.back().x - a.x) + sn * (truth.back().y - a.y);
  const double ty = -sn * (truth.back().x - a.x) + c * (truth.back().y - a.y);
  st.counters["end_error_m"] = std::hypot(est.back().x - tx, est.back().y - ty);
  st.counters["frames"] = static_cast<double>(clouds.size());
  st.counters["ms_per_frame"] = 1000 * seconds / static_cast<double>(clouds.size());
  if (st.range(0) == 0 || st.range(0) == 3) {  // the scenes that move far enough for a drift
    const eval::OdometryDrift d = eval::odometry_drift(truth, est);
    st.counters["metres"] = d.distance_m;
    st.counters["drift_m_per_100m"] = d.translation_per_100m;
    st.counters["drift_deg_per_100m"] = d.heading_per_100m_deg;
    st.counters["max_error_m"] = d.max_translation_error_m;
  }
}
BENCHMARK(BM_OdometryDrift_Sim)->ArgsProduct({{0, 1, 2, 3}, {0, 1, 2, 3}})->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
