// The figure spec reader (see include/mot3d/io/figure_spec.hpp for the schema).
#include "mot3d/io/figure_spec.hpp"

#include "mot3d/io/input_file.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/io/path_kind.hpp"
#include "mot3d/io/yaml_reader.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <filesystem>

namespace mot3d::io {

namespace fs = std::filesystem;

const std::vector<std::string>& figure_layer_names() {
  static const std::vector<std::string> names{"points", "tracks", "labels", "ellipses", "trails",
                                              "detections", "ground_truth", "grid", "ego"};
  return names;
}

namespace {

// "8.5cm", "85 mm", "3.5in" -> inches, within (0, 100] inches.
double length_in(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  const std::string s = r.text(n, key);
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    r.fail(n, key, "expected a length such as 8.5cm, 85mm or 3.5in");
  }
  std::string unit = s.substr(used);
  unit.erase(std::remove(unit.begin(), unit.end(), ' '), unit.end());
  double in = 0;
  if (unit == "cm") in = v / 2.54;
  else if (unit == "mm") in = v / 25.4;
  else if (unit == "in") in = v;
  else r.fail(n, key, "unit must be cm, mm or in (got " + quoted_value(unit) + ")");
  if (!(in > 0 && in <= 100)) r.fail(n, key, "length must be positive and at most 100 in");
  return in;
}

std::string resolve(const std::string& base, const std::string& p) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return (fs::path(base) / p).lexically_normal().string();
}

// A path field resolved against the spec's folder and checked for its kind.
std::string checked_path(const YamlReader& r, const YAML::Node& n, const std::string& key, const std::string& base,
                         PathKind kind) {
  const std::string p = resolve(base, r.text(n, key));
  if (p.empty()) r.fail(n, key, "empty path");
  const std::string problem = path_kind_problem(p, kind);
  if (!problem.empty()) r.fail(n, key, problem);
  return p;
}

}  // namespace

FigureSpec read_figure_spec(const std::string& path) {
  const YamlReader r(read_input_file(path, limits::kMaxTextFileBytes), path);
  const YAML::Node& root = r.root();
  FigureSpec spec;
  spec.path = path;
  const std::string base = fs::path(path).parent_path().string();
  bool have_panels = false;
  r.section(root, "", {
    {"page", [&](auto& n, auto& p) { r.section(n, p, {
      {"width", [&](auto& v, auto& k) { spec.width_in = length_in(r, v, k); }},
      {"height", [&](auto& v, auto& k) { spec.height_in = length_in(r, v, k); }},
      {"dpi", [&](auto& v, auto& k) { spec.dpi = r.number(v, k, 50, 1200); }},
      {"font_pt", [&](auto& v, auto& k) { spec.font_pt = r.number(v, k, 4, 30); }},
      {"serif", [&](auto& v, auto& k) { spec.serif = r.boolean(v, k); }},
      {"columns", [&](auto& v, auto& k) { spec.columns = r.integer(v, k, 1, 8); }},
      {"letters", [&](auto& v, auto& k) { spec.letters = r.boolean(v, k); }},
      {"legend", [&](auto& v, auto& k) { spec.legend = r.boolean(v, k); }}}); }},
    {"datasets", [&](auto& n, auto& p) {
      if (!n.IsMap()) r.fail(n, p, "expected a mapping of dataset names");
      for (const auto& kv : n) {
        if (!kv.first.IsScalar()) r.fail(kv.first, p, "a dataset name must be a plain name");
        const std::string name = kv.first.Scalar();
        FigureDataset d;
        // Each path must be of the kind it is read as, checked here so that the error
        // points at its line (a label file given as `points:` would draw nothing).
        auto path_field = [&](std::string& out, PathKind kind) {
          return [&, kind](auto& v, auto& k) { out = checked_path(r, v, k, base, kind); };
        };
        r.section(kv.second, p + "." + name, {
          {"points", path_field(d.points, PathKind::Clouds)}, {"tracks", path_field(d.tracks, PathKind::FileOrFolder)},
          {"detections", path_field(d.detections, PathKind::FileOrFolder)},
          {"gt", path_field(d.ground_truth, PathKind::FileOrFolder)},
          {"calib", path_field(d.calib, PathKind::FileOrFolder)}, {"poses", path_field(d.poses, PathKind::FileOrFolder)},
          {"style", path_field(d.style, PathKind::File)},
          {"sequence", [&](auto& v, auto& k) { d.sequence = r.text(v, k); }}});
        spec.datasets[name] = d;
      }
    }},
    {"panels", [&](auto& n, auto& p) {
      if (!n.IsSequence() || n.size() == 0) r.fail(n, p, "expected a non-empty list of panels");
      have_panels = true;
      for (const auto& pn : n) {
        FigurePanel panel;
        const bool is_plot = pn.IsMap() && pn["plot"];
        panel.kind = is_plot ? FigurePanel::Kind::Plot : FigurePanel::Kind::Frame;
        std::map<std::string, YamlReader::Field> common{
          {"title", [&](auto& v, auto& k) { panel.title = r.text(v, k); }},
          {"span", [&](auto& v, auto& k) { panel.span = r.integer(v, k, 1, 8); }}};
        if (is_plot) {
          common["plot"] = [&](auto& v, auto& k) {
            panel.plot = r.choice<std::string>(v, k, {{"recall", "recall"}, {"alpha", "alpha"},
                                                       {"sequences", "sequences"}, {"scores", "scores"}});
          };
          common["class"] = [&](auto& v, auto& k) { panel.class_name = r.text(v, k); };
          common["metric"] = [&](auto& v, auto& k) {
            panel.metric = r.choice<std::string>(v, k, {{"HOTA", "HOTA"}, {"DetA", "DetA"}, {"AssA", "AssA"},
                                                         {"MOTA", "MOTA"}, {"MOTP", "MOTP"}, {"Recall", "Recall"}});
          };
          common["results"] = [&](auto& v, auto& k) {
            if (!v.IsSequence() || v.size() == 0) r.fail(v, k, "expected a list of {label, file}");
            for (const auto& e : v) {
              FigureResults res;
              r.section(e, k, {{"label", [&](auto& x, auto& kk) { res.label = r.text(x, kk); }},
                               {"file", [&](auto& x, auto& kk) { res.file = checked_path(r, x, kk, base, PathKind::File); }}});
              if (res.file.empty()) r.fail(e, k, "every result needs a file");
              if (res.label.empty()) res.label = fs::path(res.file).stem().string();
              panel.results.push_back(res);
            }
          };
        } else {
          common["frame"] = [&](auto& v, auto& k) { panel.frame = r.integer(v, k, 0, 100000000); };
          common["dataset"] = [&](auto& v, auto& k) { panel.dataset = r.text(v, k); };
          common["view"] = [&](auto& v, auto& k) {
            panel.view = r.choice<std::string>(v, k, {{"bev", "bev"}, {"chase", "chase"}});
          };
          common["layers"] = [&](auto& v, auto& k) {
            if (!v.IsSequence()) r.fail(v, k, "expected a list of layer names");
            std::vector<std::string> layers;
            std::vector<std::pair<std::string, std::string>> known;
            for (const auto& l : figure_layer_names()) known.emplace_back(l, l);
            for (const auto& e : v) layers.push_back(r.choice<std::string>(e, k, known));
            panel.layers = layers;
          };
          common["camera"] = [&](auto& v, auto& k) {
            auto& c = panel.camera;
            r.section(v, k, {
              {"half_height_m", [&](auto& x, auto& kk) { c.half_height_m = r.number(x, kk, 1, 500); }},
              {"ahead_m", [&](auto& x, auto& kk) { c.ahead_m = r.number(x, kk, -200, 200); }},
              {"behind_m", [&](auto& x, auto& kk) { c.behind_m = r.number(x, kk, 0, 200); }},
              {"above_m", [&](auto& x, auto& kk) { c.above_m = r.number(x, kk, 0, 200); }},
              {"look_ahead_m", [&](auto& x, auto& kk) { c.look_ahead_m = r.number(x, kk, -200, 200); }},
              {"view_angle_deg", [&](auto& x, auto& kk) { c.view_angle_deg = r.number(x, kk, 5, 150); }}});
          };
        }
        r.section(pn, p + "[" + std::to_string(spec.panels.size()) + "]", common);
        if (panel.kind == FigurePanel::Kind::Frame) {
          if (panel.dataset.empty() && spec.datasets.size() == 1) panel.dataset = spec.datasets.begin()->first;
          if (!spec.datasets.count(panel.dataset))
            r.fail(pn, "dataset", "unknown dataset " + quoted_value(panel.dataset) + " (define it under datasets:, before panels:)");
        } else if (panel.results.empty()) {
          r.fail(pn, "results", "a plot panel needs results: [{label, file}]");
        }
        if (panel.span > spec.columns) r.fail(pn, "span", "wider than page.columns");
        spec.panels.push_back(std::move(panel));
      }
    }},
  });
  if (!have_panels) throw ParseError(path, 0, "no panels: the spec needs a 'panels' list");
  if (spec.width_in * spec.dpi > 16384 || spec.height_in * spec.dpi > 16384)
    throw ParseError(path, 0, "page too large: at most 16384 pixels a side at this dpi");
  return spec;
}

}  // namespace mot3d::io
