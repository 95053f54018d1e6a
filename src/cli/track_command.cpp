// Placeholder until the tracker lands.
#include "commands.hpp"

#include <cstdlib>
#include <iostream>

namespace mot3d::cli {

void add_track_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("track", "(not built yet)");
  cmd->allow_extras();
  cmd->callback([] {
    std::cerr << "mot3d track: not built yet\n";
    std::exit(2);
  });
}

}  // namespace mot3d::cli
