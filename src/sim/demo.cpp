#include "mot3d/sim/demo.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mot3d::sim {

namespace fs = std::filesystem;

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Last `n` lines of a log, indented, for failure reports.
std::string tail(const std::string& text, int n) {
  std::size_t pos = text.size();
  while (pos > 0 && text[pos - 1] == '\n') --pos;
  const std::size_t end = pos;
  for (int i = 0; i < n && pos > 0; ++i) {
    pos = text.rfind('\n', pos - 1);
    if (pos == std::string::npos) {
      pos = 0;
      break;
    }
  }
  std::string t = text.substr(pos == 0 ? 0 : pos + 1, end - (pos == 0 ? 0 : pos + 1));
  std::string out;
  std::istringstream in(t);
  for (std::string line; std::getline(in, line);) out += "      " + line + "\n";
  return out;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

struct Layout {
  fs::path root, data, tracks, states, render, logs, video;
  explicit Layout(const std::string& out)
      : root(out), data(root / "data"), tracks(root / "tracks"), states(root / "states"),
        render(root / "render"), logs(root / "logs"), video(root / "demo.mp4") {}
};

// Classes that have labels in the simulated sequence (only those are evaluated).
std::vector<std::string> labelled_classes(const Layout& L) {
  std::vector<std::string> out;
  const std::string text = read_all((L.data / "label_02" / "0000.txt").string());
  for (const char* c : {"Car", "Pedestrian", "Cyclist"})
    if (text.find(std::string(" ") + c + " ") != std::string::npos) out.push_back(c);
  return out;
}

// One summary row from the evaluator's JSON (classes[0]); the log tail if unreadable.
std::string metric_header() {
  return "  class        sAMOTA    MOTA    MOTP    HOTA   IDS  FRAG    FP    FN\n";
}

std::string metric_row(const std::string& json_path, const std::string& log) {
  try {
    const auto j = nlohmann::json::parse(read_all(json_path));
    const auto& c = j.at("classes").at(0);
    auto num = [&](const char* k) {
      return c.contains(k) && c[k].is_number() ? c[k].get<double>() : std::nan("");
    };
    char buf[200];
    std::snprintf(buf, sizeof buf, "  %-11s %7.4f %7.4f %7.4f %7.4f %5.0f %5.0f %5.0f %5.0f\n",
                  c.value("class", std::string("?")).c_str(), num("sAMOTA"), num("MOTA"),
                  num("MOTP"), num("HOTA"), num("IDS"), num("FRAG"), num("FP"), num("FN"));
    return buf;
  } catch (const std::exception&) {
    return tail(read_all(log), 12);
  }
}

}  // namespace

DemoReport run_demo(const DemoOptions& opt, std::ostream& out, const StepRunner& runner) {
  const Layout L(opt.output);
  fs::create_directories(L.logs);
  DemoReport report;
  const auto t_start = std::chrono::steady_clock::now();

  auto run = [&](DemoStep step) -> const DemoStep& {
    step.log = (L.logs / (step.name + ".log")).string();
    for (char& ch : step.log)
      if (ch == ' ') ch = '_';
    out << "  " << step.name << " ... " << std::flush;
    const auto t0 = std::chrono::steady_clock::now();
    step.exit_code = runner(opt.executable, step.args, step.log);
    step.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (step.exit_code == 0) {
      out << "ok (" << seconds(step.seconds) << ")\n";
    } else if (step.exit_code == kNotBuiltExit) {
      step.note = "not built yet in this version (exit 2)";
      out << "NOT BUILT YET: `mot3d " << step.args.front() << "` exited 2; carrying on\n";
    } else {
      report.ok = false;
      step.note = "failed with exit " + std::to_string(step.exit_code);
      out << "FAILED (exit " << step.exit_code << "), log " << step.log << ":\n"
          << tail(read_all(step.log), 8);
    }
    report.steps.push_back(step);
    return report.steps.back();
  };
  auto skip = [&](const std::string& name, const std::string& why) {
    DemoStep s;
    s.name = name;
    s.note = "skipped: " + why;
    out << "  " << name << " ... skipped (" << why << ")\n";
    report.steps.push_back(s);
  };

  out << "mot3d demo: simulate -> track -> eval -> render into " << L.root.string() << "\n";
  DemoStep sim{"simulate", {"simulate", "--output", L.data.string()}, "", -1, "", 0};
  if (!opt.scenario.empty()) sim.args.insert(sim.args.end(), {"--scenario", opt.scenario});
  if (!opt.seed.empty()) sim.args.insert(sim.args.end(), {"--seed", opt.seed});
  const bool have_data = run(sim).exit_code == 0;

  bool have_tracks = false;
  if (!have_data) {
    skip("track", "no simulated data");
  } else {
    DemoStep tr{"track",
                {"track", "--format", "kitti", "--detections", (L.data / "detection").string(),
                 "--category", "all", "--output", L.tracks.string(), "--calib",
                 (L.data / "calib").string(), "--poses", (L.data / "poses").string(),
                 "--export-states", L.states.string(), "--quiet"},
                "", -1, "", 0};
    have_tracks = run(tr).exit_code == 0;
  }

  std::vector<std::string> eval_logs, eval_json;
  if (!have_tracks) {
    skip("eval", have_data ? "no tracks" : "no simulated data");
  } else {
    for (const auto& cls : labelled_classes(L)) {
      const std::string json = (L.root / ("metrics_" + cls + ".json")).string();
      DemoStep ev{"eval " + cls,
                  {"eval", "--format", "kitti", "--gt", (L.data / "label_02").string(), "--results",
                   L.tracks.string(), "--category", cls, "--iou", "0.25", "--json", json},
                  "", -1, "", 0};
      const auto& done = run(ev);
      if (done.exit_code == 0) {
        eval_logs.push_back(done.log);
        eval_json.push_back(json);
      }
      if (done.exit_code == kNotBuiltExit) break;  // the same for every class
    }
  }

  bool have_video = false;
  if (!have_data) {
    skip("render", "no simulated data");
  } else {
    DemoStep rd{"render",
                {"render", "--format", "kitti", "--sequence", "0000", "--points",
                 (L.data / "velodyne" / "0000").string(), "--gt", (L.data / "label_02").string(),
                 "--detections", (L.data / "detection").string(), "--calib",
                 (L.data / "calib").string(), "--output", L.render.string(), "--video",
                 L.video.string()},
                "", -1, "", 0};
    // The state export carries confidence, high/low and the predicted covariance, so the
    // video shows confidence colours and ellipses (a KITTI result file would not).
    if (have_tracks) rd.args.insert(rd.args.end(), {"--tracks", L.states.string()});
    have_video = run(rd).exit_code == 0;
  }

  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  out << "\nWhere everything is:\n";
  if (have_data) {
    out << "  dataset      " << L.data.string()
        << "/  (label_02, detection/sim_*, calib, velodyne, poses, manifest.json)\n";
  }
  if (have_tracks) out << "  tracks       " << L.tracks.string() << "/0000.txt   states " << L.states.string() << "/\n";
  for (const auto& j : eval_json) out << "  metrics      " << j << "\n";
  if (have_video) out << "  video        " << L.video.string() << "   frames " << L.render.string() << "/\n";
  out << "  logs         " << L.logs.string() << "/\n";
  for (const auto& s : report.steps)
    if (!s.note.empty()) out << "  note: " << s.name << ": " << s.note << "\n";

  if (!eval_json.empty()) {
    out << "\nMetrics (KITTI protocol as AB3DMOT evaluates it, 3D IoU 0.25; full tables in the logs):\n";
    out << metric_header();
    for (std::size_t i = 0; i < eval_json.size(); ++i) out << metric_row(eval_json[i], eval_logs[i]);
  }
  out << "\nDemo " << (report.ok ? "finished" : "FAILED") << " in " << seconds(total) << ".\n";
  return report;
}

}  // namespace mot3d::sim
