// Placeholder: this sub-command has not landed yet.
#include "commands.hpp"

#include <cstdlib>
#include <iostream>

namespace mot3d::cli {

void add_eval_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "(not built yet)");
  cmd->allow_extras();
  cmd->callback([] {
    std::cerr << "mot3d eval: not built yet in this version\n";
    std::exit(2);
  });
}

}  // namespace mot3d::cli
