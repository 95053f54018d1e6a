#include "commands.hpp"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"mot3d: online 3D multi-object tracking (Dao & Fremont two-stage association), "
               "KITTI evaluation, headless rendering and a synthetic LiDAR demo"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mot3d 0.1.0");
  mot3d::cli::add_track_command(app);
  mot3d::cli::add_eval_command(app);
  mot3d::cli::add_render_command(app);
  mot3d::cli::add_simulate_command(app);
  mot3d::cli::add_demo_command(app);
  mot3d::cli::add_inspect_command(app);
  mot3d::cli::add_plot_command(app);
  mot3d::cli::add_figure_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "mot3d: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
