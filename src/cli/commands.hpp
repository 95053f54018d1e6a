// Each sub-command registers itself on the app; main() only wires them up.
#pragma once

#include <CLI/CLI.hpp>

namespace mot3d::cli {

void add_track_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_inspect_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_crossval_command(CLI::App& app);
void add_merge_command(CLI::App& app);
// In the visual plugin only (visual_commands.hpp).
void add_render_command(CLI::App& app);
void add_demo_command(CLI::App& app);
void add_detect_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_figure_command(CLI::App& app);

}  // namespace mot3d::cli
