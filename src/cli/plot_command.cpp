// `mot3d plot`: metric plots of `mot3d eval --json` reports -> PDF (+ SVG/EPS) and PNG.
#include "commands.hpp"
#include "path_checks.hpp"

#include <cstdlib>
#include <iostream>

#ifdef MOT3D_HAVE_VIEWER
#include "arguments.hpp"

#include "mot3d/viewer/figure.hpp"
#include "mot3d/viewer/plots.hpp"

#include <filesystem>
#include <memory>
#endif

namespace mot3d::cli {

#ifdef MOT3D_HAVE_VIEWER

namespace {

struct PlotArgs {
  std::vector<std::string> results;  // LABEL=FILE or FILE
  std::string output, plots = "recall,alpha,sequences,scores", class_name = "car", metric = "HOTA",
              formats = "pdf";
  double width_cm = 8.5, height_cm = 6.0, dpi = 300, font_pt = 8;
  bool serif = false, quiet = false;
};

void run(const PlotArgs& a) {
  std::vector<viewer::ResultSet> sets;
  for (const auto& r : a.results) {
    const auto eq = r.find('=');
    const std::string file = eq == std::string::npos ? r : r.substr(eq + 1);
    const std::string label = eq == std::string::npos ? std::filesystem::path(file).stem().string() : r.substr(0, eq);
    sets.push_back({label, io::read_eval_json(file)});
  }
  std::vector<viewer::VectorFormat> formats;
  for (const auto& f : split_list(a.formats)) formats.push_back(viewer::vector_format_from_string(f));
  std::vector<viewer::MetricPlot> kinds;
  for (const auto& p : split_list(a.plots)) kinds.push_back(viewer::metric_plot_from_string(p));
  if (kinds.empty()) throw std::invalid_argument("--plots: no plot named");
  viewer::PlotOptions o;
  o.class_name = a.class_name;
  o.metric = a.metric;
  o.font_pt = a.font_pt;
  o.serif = a.serif;
  // Build every plot first, so that bad input writes nothing.
  std::vector<std::pair<viewer::MetricPlot, viewer::Plot>> plots;
  for (auto k : kinds) plots.emplace_back(k, viewer::make_metric_plot(k, sets, o));
  const viewer::PageSize size{a.width_cm / 2.54, a.height_cm / 2.54, a.dpi};
  if (size.width_px() > 16384 || size.height_px() > 16384 || size.width_px() < 64 || size.height_px() < 64)
    throw std::invalid_argument("--width-cm/--height-cm/--dpi: the plot must be 64 to 16384 pixels a side");
  std::filesystem::create_directories(a.output);
  viewer::Renderer renderer(size.width_px(), size.height_px());
  viewer::VectorOptions vo;
  vo.pdf.page_width_points = size.width_in * 72;  // the PDF page at --width-cm x --height-cm
  vo.pdf.page_height_points = size.height_in * 72;
  for (const auto& [k, plot] : plots) {
    const std::string stem = a.output + "/" + viewer::to_string(k);
    viewer::write_page(renderer, viewer::plot_page(plot, size), stem, formats, vo);
    if (!a.quiet) std::cerr << "mot3d plot: " << stem << ".png" << (formats.empty() ? "" : " and vector files") << "\n";
  }
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto a = std::make_shared<PlotArgs>();
  auto* cmd = app.add_subcommand("plot", "Metric plots (PDF/SVG/EPS + PNG) of mot3d eval --json reports: curves over "
                                         "recall and alpha, per-sequence bars, score histograms");
  cmd->add_option("--results", a->results, "Eval JSON report, as LABEL=FILE or FILE (repeat to compare sets)")
      ->required()
      ->check(labelled_path_of(io::PathKind::File));
  cmd->add_option("--output", a->output, "Output folder: recall.pdf/.png, alpha.*, sequences.*, scores.*")->required();
  cmd->add_option("--plots", a->plots, "Which plots: recall,alpha,sequences,scores")->capture_default_str();
  cmd->add_option("--class", a->class_name, "Class in the reports (car, pedestrian, cyclist)")->capture_default_str();
  cmd->add_option("--metric", a->metric, "Per-sequence bars: HOTA, DetA, AssA, MOTA, MOTP or Recall")
      ->capture_default_str();
  cmd->add_option("--formats", a->formats, "Vector formats besides PNG: pdf,svg,eps (empty: PNG only)")
      ->capture_default_str();
  cmd->add_option("--width-cm", a->width_cm, "Plot width (8.5 cm: one paper column)")->capture_default_str()
      ->check(CLI::Range(1.0, 100.0));
  cmd->add_option("--height-cm", a->height_cm, "Plot height")->capture_default_str()->check(CLI::Range(1.0, 100.0));
  cmd->add_option("--dpi", a->dpi, "Pixels per inch of the PNG")->capture_default_str()->check(CLI::Range(50.0, 1200.0));
  cmd->add_option("--font-pt", a->font_pt, "Font size of labels and legend, points")->capture_default_str()
      ->check(CLI::Range(4.0, 30.0));
  cmd->add_flag("--serif", a->serif, "Times instead of Helvetica/Arial");
  cmd->add_flag("--quiet", a->quiet, "Print nothing");
  cmd->callback([a] { run(*a); });
}

#else

void add_plot_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("plot", "(not built: configure with -DMOT3D_WITH_VIEWER=ON)");
  cmd->allow_extras();
  cmd->callback([] {
    std::cerr << "mot3d plot: not built in this version (configure with -DMOT3D_WITH_VIEWER=ON)\n";
    std::exit(2);
  });
}

#endif

}  // namespace mot3d::cli
