// Entry point of libmot3d_visual.so: the sub-commands that draw (see visual_commands.hpp).
#include "app_main.hpp"
#include "commands.hpp"

#include "mot3d/io/output_run.hpp"

extern "C" __attribute__((visibility("default"))) int mot3d_visual_main(int argc, char** argv) {
  mot3d::io::install_interrupt_cleanup();  // this library's own list of temporaries
  CLI::App app{mot3d::cli::kAppDescription};
  app.require_subcommand(1);
  mot3d::cli::add_render_command(app);
  mot3d::cli::add_demo_command(app);
  mot3d::cli::add_inspect_command(app);
  mot3d::cli::add_detect_command(app);
  mot3d::cli::add_run_command(app);
  mot3d::cli::add_plot_command(app);
  mot3d::cli::add_figure_command(app);
  return mot3d::cli::run_app(app, argc, argv);
}
