// `mot3d merge`: the part folders of a sharded run (--shard I/N) -> the files one run writes.
#include "path_checks.hpp"
#include "commands.hpp"

#include "mot3d/io/eval_sequence_table.hpp"
#include "mot3d/io/output_run.hpp"
#include "mot3d/io/shard_part.hpp"

#include <cstdio>
#include <memory>

namespace mot3d::cli {

namespace {

struct MergeArgs {
  std::string output;
  std::vector<std::string> parts;
  bool quiet = false;
};

void run_merge(const MergeArgs& a) {
  // eval's table over every sequence is in no part: it is built from the merged reports.
  const auto finish = [](io::OutputRun& run, const std::vector<io::PartManifest>& ps) {
    if (ps.front().command == "eval") io::write_eval_sequence_table(run.staging(), ps.front().items);
  };
  const auto parts = io::merge_part_files(a.parts, a.output, finish);
  if (a.quiet) return;
  std::size_t files = 0;
  for (const auto& p : parts) files += p.files.size();
  std::printf("mot3d merge: %zu parts of '%s', %zu items, %zu files -> %s\n", parts.size(), parts.front().command.c_str(),
              parts.front().items.size(), files, a.output.c_str());
}

}  // namespace

void add_merge_command(CLI::App& app) {
  auto a = std::make_shared<MergeArgs>();
  auto* cmd = app.add_subcommand("merge", "Combine the part folders of a --shard I/N run (track, detect, render, run, "
                                          "eval --each-sequence) into the files one run writes");
  cmd->add_option("--output", a->output,
                  "Folder to write (what the command's --output, eval's --each-sequence, is in one run)")
      ->required();
  cmd->add_option("parts", a->parts, "The N part folders (each with mot3d-part.json), in any order")
      ->required()
      ->check(kFolder);
  cmd->add_flag("--quiet", a->quiet, "Print nothing on success");
  cmd->callback([a] { run_merge(*a); });
}

}  // namespace mot3d::cli
