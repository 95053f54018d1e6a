#include "mot3d/pipeline/demo.hpp"

#include "mot3d/io/dataset_layout.hpp"

#include "mot3d/eval.hpp"
#include "mot3d/io/kitti.hpp"
#include "mot3d/pipeline/track_dataset.hpp"
#include "mot3d/sim/scenario_yaml.hpp"
#include "mot3d/sim/writer.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>

namespace mot3d::pipeline {

namespace fs = std::filesystem;

DemoPaths::DemoPaths(const std::string& output)
    : data((fs::path(output) / "data").string()), tracks((fs::path(output) / "tracks").string()),
      states((fs::path(output) / "states").string()), render((fs::path(output) / "render").string()),
      video((fs::path(output) / "demo.mp4").string()) {}

namespace {

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

std::uint64_t parse_seed(const std::string& s) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 19)
    throw std::invalid_argument("--seed: must be a non-negative integer, got " + quoted_value(s));
  return std::stoull(s);
}

std::string metric_row(const eval::ClassResult& c) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "  %-11s %7.4f %7.4f %7.4f %7.4f %5ld %5ld %5ld %5ld\n", to_string(c.category),
                c.samota, c.best.mota, c.best.motp, c.hota.hota, c.best.ids, c.best.frag, c.best.fp, c.best.fn);
  return buf;
}

}  // namespace

DemoReport run_demo(const DemoOptions& opt, std::ostream& out, const DemoRenderer& render) {
  const DemoPaths P(opt.output);
  DemoReport report;
  const auto t_start = std::chrono::steady_clock::now();

  // Runs one step; a thrown exception fails the step (and the demo) with its message.
  auto run = [&](const std::string& name, const std::function<void()>& body) {
    DemoStep step;
    step.name = name;
    out << "  " << name << " ... " << std::flush;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      body();
      step.ok = true;
    } catch (const std::exception& e) {
      step.note = e.what();
    }
    step.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (step.ok) {
      out << "ok (" << seconds(step.seconds) << ")\n";
    } else {
      report.ok = false;
      out << "FAILED: " << step.note << "\n";
    }
    report.steps.push_back(step);
    return step.ok;
  };
  auto skip = [&](const std::string& name, const std::string& why) {
    out << "  " << name << " ... skipped (" << why << ")\n";
    report.steps.push_back({name, false, "skipped: " + why, 0});
  };

  out << "mot3d demo: simulate -> track -> eval -> render into " << opt.output << "\n";
  std::vector<Category> labelled;
  const bool have_data = run("simulate", [&] {
    const sim::Scenario s = opt.scenario.empty() ? sim::default_scenario() : sim::load_scenario(opt.scenario);
    sim::SimulateOptions o;
    o.output_dir = P.data;
    o.seed = opt.seed.empty() ? s.seed : parse_seed(opt.seed);
    o.scenario_source = opt.scenario.empty() ? sim::kDefaultScenarioName : opt.scenario;
    sim::write_simulation(s, o);
    // Only classes with ground truth are evaluated.
    for (const auto& g : io::read_kitti_tracking(P.data + "/label_02/0000.txt")) {
      const Category c = category_from_string(g.type);
      if (c != Category::Unknown && std::find(labelled.begin(), labelled.end(), c) == labelled.end())
        labelled.push_back(c);
    }
  });

  bool have_tracks = false;
  if (!have_data) {
    skip("track", "no simulated data");
  } else {
    have_tracks = run("track", [&] {
      KittiTrackJob job;
      job.detections = io::DatasetTree{P.data}.detections();
      job.classes = {Category::Car, Category::Pedestrian, Category::Cyclist};
      job.output = P.tracks;
      job.calib = io::DatasetTree{P.data}.calib();
      job.poses = io::DatasetTree{P.data}.poses();
      job.export_states = P.states;
      job.config = preset(default_preset_name(/*with_ego_poses=*/true));
      track_kitti_dataset(job);
    });
  }

  std::vector<eval::ClassResult> metrics;
  std::vector<std::string> metric_files;
  if (!have_tracks) {
    skip("eval", have_data ? "no tracks" : "no simulated data");
  } else {
    for (Category c : {Category::Car, Category::Pedestrian, Category::Cyclist}) {
      if (std::find(labelled.begin(), labelled.end(), c) == labelled.end()) continue;
      const std::string json = (fs::path(opt.output) / (std::string("metrics_") + to_string(c) + ".json")).string();
      run(std::string("eval ") + to_string(c), [&] {
        eval::KittiEvalRequest req;
        req.gt_dir = io::DatasetTree{P.data}.labels();
        req.results_dir = P.tracks;
        req.categories = {c};
        req.iou_threshold = 0.25;
        const eval::EvalReport rep = eval::evaluate_kitti(req);
        eval::write_report_json(json, rep);
        metrics.push_back(rep.classes.at(0));
        metric_files.push_back(json);
      });
    }
  }

  bool have_video = false;
  if (!have_data) {
    skip("render", "no simulated data");
  } else if (!render) {
    skip("render", "this build has no renderer");
  } else {
    have_video = run("render", [&] { render(P, have_tracks); });
  }

  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  out << "\nWhere everything is:\n";
  if (have_data) out << "  dataset      " << P.data << "/  (label_02, detection/sim_*, calib, velodyne, poses, manifest.json)\n";
  if (have_tracks) out << "  tracks       " << P.tracks << "/0000.txt   states " << P.states << "/\n";
  for (const auto& j : metric_files) out << "  metrics      " << j << "\n";
  if (have_video) out << "  video        " << P.video << "   frames " << P.render << "/\n";
  for (const auto& s : report.steps)
    if (!s.note.empty()) out << "  note: " << s.name << ": " << s.note << "\n";
  if (!metrics.empty()) {
    out << "\nMetrics (KITTI protocol as AB3DMOT evaluates it, 3D IoU 0.25):\n"
        << "  class        sAMOTA    MOTA    MOTP    HOTA   IDS  FRAG    FP    FN\n";
    for (const auto& m : metrics) out << metric_row(m);
  }
  out << "\nDemo " << (report.ok ? "finished" : "FAILED") << " in " << seconds(total) << ".\n";
  return report;
}

}  // namespace mot3d::pipeline
