// Placeholder: this sub-command has not landed yet.
#include "commands.hpp"

#include <cstdlib>
#include <iostream>

namespace mot3d::cli {

void add_render_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "(not built yet)");
  cmd->allow_extras();
  cmd->callback([] {
    std::cerr << "mot3d render: not built yet in this version\n";
    std::exit(2);
  });
}

}  // namespace mot3d::cli
