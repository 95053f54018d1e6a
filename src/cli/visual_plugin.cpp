// Entry point of libmot3d_visual.so: the sub-commands that read clouds or draw (see
// visual_commands.hpp).
#include "app_main.hpp"
#include "commands.hpp"

#include "mot3d/io/output_run.hpp"

#include <stdexcept>
#include <string>

extern "C" __attribute__((visibility("default"))) int mot3d_visual_main(int argc, char** argv) {
  mot3d::io::install_interrupt_cleanup();  // this library's own list of temporaries
  CLI::App app{mot3d::cli::kAppDescription};
  app.require_subcommand(1);
  mot3d::cli::add_detect_command(app);
  mot3d::cli::add_run_command(app);
#ifdef MOT3D_HAVE_VIEWER
  mot3d::cli::add_render_command(app);
  mot3d::cli::add_demo_command(app);
  mot3d::cli::add_inspect_command(app);
  mot3d::cli::add_plot_command(app);
  mot3d::cli::add_figure_command(app);
#else
  // Built with point clouds but without the viewer: the drawing commands say so.
  for (const char* name : {"render", "demo", "inspect", "plot", "figure"})
    app.add_subcommand(name, "needs the renderer")->allow_extras()->callback([name] {
      throw std::invalid_argument(std::string("`mot3d ") + name +
                                  "` needs the renderer, which this build does not have (configure with "
                                  "-DMOT3D_WITH_VIEWER=ON)");
    });
#endif
  return mot3d::cli::run_app(app, argc, argv);
}
