#include "app_main.hpp"
#include "commands.hpp"
#include "visual_commands.hpp"

#include "mot3d/io/output_run.hpp"

int main(int argc, char** argv) {
  using namespace mot3d::cli;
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
  // Listed in --help; they never run here (wants_visual sends them to the plugin).
  for (const auto& c : kVisualCommands) app.add_subcommand(c.name, c.description);
  return run_app(app, argc, argv);
}
