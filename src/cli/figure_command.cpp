// `mot3d figure SPEC.yaml`: a multi-panel paper figure -> OUT.pdf and OUT.png.
#include "commands.hpp"
#include "path_checks.hpp"

#include <cstdlib>
#include <iostream>

#ifdef MOT3D_HAVE_VIEWER
#include "arguments.hpp"

#include "mot3d/io/figure_spec.hpp"
#include "mot3d/viewer/figure.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#endif

namespace mot3d::cli {

#ifdef MOT3D_HAVE_VIEWER

namespace {

struct FigureArgs {
  std::string spec, output, formats = "pdf";
  bool points_vector = false, quiet = false;
  std::size_t point_budget = 30000;
  std::optional<double> dpi;
};

void run(const FigureArgs& a) {
  io::FigureSpec spec = io::read_figure_spec(a.spec);
  if (a.dpi) spec.dpi = *a.dpi;
  if (spec.width_in * spec.dpi > 16384 || spec.height_in * spec.dpi > 16384)
    throw std::invalid_argument("--dpi: the page would exceed 16384 pixels a side");
  std::vector<viewer::VectorFormat> formats;
  for (const auto& f : split_list(a.formats)) formats.push_back(viewer::vector_format_from_string(f));
  std::string stem = a.output;
  if (stem.empty()) stem = (std::filesystem::path(a.spec).parent_path() / std::filesystem::path(a.spec).stem()).string();
  for (const char* ext : {".pdf", ".png", ".svg", ".eps"})  // OUT.pdf given: the stem is OUT
    if (stem.size() > 4 && stem.compare(stem.size() - 4, 4, ext) == 0) stem.resize(stem.size() - 4);
  const viewer::Page page = viewer::build_figure_page(spec);  // everything read before anything is written
  if (std::filesystem::path(stem).has_parent_path()) std::filesystem::create_directories(std::filesystem::path(stem).parent_path());
  viewer::Renderer renderer(page.width, page.height);
  viewer::VectorOptions vo;
  vo.points_as_vectors = a.points_vector;
  vo.point_budget = a.point_budget;
  vo.title = std::filesystem::path(a.spec).stem().string();
  vo.pdf.page_width_points = spec.width_in * 72;  // the PDF page at the spec's size, not its pixels
  vo.pdf.page_height_points = spec.height_in * 72;
  viewer::write_page(renderer, page, stem, formats, vo);
  if (!a.quiet)
    std::cerr << "mot3d figure: " << stem << ".png (" << page.width << "x" << page.height << " px)"
              << (formats.empty() ? "" : " and " + a.formats) << "\n";
}

}  // namespace

void add_figure_command(CLI::App& app) {
  auto a = std::make_shared<FigureArgs>();
  auto* cmd = app.add_subcommand("figure", "A multi-panel paper figure from a YAML spec (rendered frames, metric "
                                           "plots, panel letters, shared legend) -> PDF and PNG");
  cmd->add_option("spec", a->spec, "Figure spec YAML (see examples/figures/)")->required()->check(kFile);
  cmd->add_option("--output", a->output, "Output stem: OUT.pdf and OUT.png (default: next to the spec)");
  cmd->add_option("--formats", a->formats, "Vector formats besides PNG: pdf,svg,eps")->capture_default_str();
  cmd->add_flag("--points-vector", a->points_vector, "Points as vector dots (default: rasterised into the page)");
  cmd->add_option("--point-budget", a->point_budget, "Most vector points with --points-vector")->capture_default_str();
  cmd->add_option("--dpi", a->dpi, "Override the spec's page dpi (e.g. 100 for a preview)")
      ->check(CLI::Range(50.0, 1200.0));
  cmd->add_flag("--quiet", a->quiet, "Print nothing");
  cmd->callback([a] { run(*a); });
}

#else

void add_figure_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("figure", "(not built: configure with -DMOT3D_WITH_VIEWER=ON)");
  cmd->allow_extras();
  cmd->callback([] {
    std::cerr << "mot3d figure: not built in this version (configure with -DMOT3D_WITH_VIEWER=ON)\n";
    std::exit(2);
  });
}

#endif

}  // namespace mot3d::cli
