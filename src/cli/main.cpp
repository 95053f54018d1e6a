#include "app_main.hpp"
#include "commands.hpp"
#include "visual_commands.hpp"

#include "mot3d/io/output_run.hpp"

#ifdef MOT3D_RENDER_HELP
#include "render_options.hpp"

#include <cstring>

namespace {

bool asks_for_help(int argc, char** argv) {
  for (int i = 2; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) return true;
  return false;
}

}  // namespace
#endif

int main(int argc, char** argv) {
  using namespace mot3d::cli;
#ifdef MOT3D_RENDER_HELP
  // The options are known here: help without loading the renderer (VTK, GL, FFmpeg).
  if (argc >= 3 && std::strcmp(argv[1], "render") == 0 && asks_for_help(argc, argv)) {
    CLI::App app{kAppDescription};
    RenderOptions options;
    define_render_options(app, options);
    return run_app(app, argc, argv);
  }
#endif
  if (wants_visual(argc, argv)) return run_visual(argc, argv);
  // Before any thread exists: SIGINT/SIGTERM remove this run's temporaries. (The plugin
  // has its own copy of the io library, and so of the list of temporaries: it installs
  // its own handler instead.)
  mot3d::io::install_interrupt_cleanup();
  CLI::App app{kAppDescription};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mot3d 0.1.0");
  add_track_command(app);
  add_eval_command(app);
  add_simulate_command(app);
  add_inspect_command(app);
  add_compare_command(app);
  add_crossval_command(app);
  add_merge_command(app);
  // Listed in --help; they never run here (wants_visual sends them to the plugin).
  for (const auto& c : kVisualCommands) app.add_subcommand(c.name, c.description);
  return run_app(app, argc, argv);
}
