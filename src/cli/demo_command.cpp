// `mot3d demo`: the README's first command (src/sim/demo.cpp does the work).
#include "commands.hpp"

#include "mot3d/sim/demo.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

namespace mot3d::cli {

void add_demo_command(CLI::App& app) {
  auto opt = std::make_shared<sim::DemoOptions>();
  auto* cmd = app.add_subcommand(
      "demo", "Simulate a scenario, track it, evaluate and render it (each step a child process)");
  cmd->add_option("--scenario", opt->scenario, "Scenario YAML (default: the embedded intersection)");
  cmd->add_option("--output", opt->output, "Output folder (default output/demo)");
  cmd->add_option("--seed", opt->seed, "Random seed (default: the scenario's seed)");
  cmd->callback([opt] {
    std::error_code ec;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    opt->executable = ec ? "/proc/self/exe" : self.string();
    const auto report = sim::run_demo(*opt, std::cout);
    if (!report.ok) std::exit(1);
  });
}

}  // namespace mot3d::cli
