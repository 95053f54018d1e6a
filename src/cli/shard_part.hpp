// `--shard I/N` on the commands that work through a list of sequences: which items of the
// ordered list this process does, and its part folder (the command's --output), written
// through one io::OutputRun and committed with the manifest last (mot3d/io/shard_part.hpp).
// Every output of a shard lies inside its part folder, so that `mot3d merge` can put the
// parts together into what one run writes.
#pragma once

#include "arguments.hpp"

#include "mot3d/io/output_run.hpp"
#include "mot3d/io/sequence.hpp"
#include "mot3d/io/shard_part.hpp"
#include "mot3d/shard.hpp"
#include "mot3d/strings.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mot3d::cli {

/// Adds `--shard I/N` to `cmd`, bound to `text`; the part folder is the option `into`.
inline CLI::Option* add_shard_option(CLI::App* cmd, std::string& text, const std::string& into = "--output") {
  return cmd->add_option("--shard", text,
                         "Do part I of N of the sequence list (0 <= I < N) into " + into +
                             " as a part folder; `mot3d merge` combines the N parts (docs/cluster.md)");
}

class ShardPart {
 public:
  /// Parses `shard_text`, creates and locks the part folder `output`.
  ShardPart(std::string command, const std::string& shard_text, const std::string& output)
      : command_(std::move(command)), shard_(parse_shard(shard_text, "--shard")), run_(output) {}

  const Shard& shard() const { return shard_; }
  const std::string& staging() const { return run_.staging(); }

  /// The items of the whole ordered list that this part does (recorded for the manifest).
  std::vector<std::string> items(const std::vector<std::string>& all) {
    items_ = all;
    return items_of_shard(all, shard_);
  }

  /// Where to write `path`, an output that must lie inside the part folder (empty stays
  /// empty). Its place in the part is part of the fingerprint.
  std::string staged(const std::string& path, const std::string& option) {
    if (path.empty()) return path;
    namespace fs = std::filesystem;
    const fs::path rel = fs::weakly_canonical(fs::absolute(path)).lexically_relative(fs::weakly_canonical(fs::absolute(run_.folder())));
    if (rel.empty() || *rel.begin() == ".." || rel == ".")
      throw std::invalid_argument(option + ": with --shard every output goes inside the part folder --output " +
                                  quoted_value(run_.folder()) + " (got " + quoted_value(path) + ")");
    placed_.emplace_back(option, rel.generic_string());
    return (fs::path(run_.staging()) / rel).string();
  }

  /// Fingerprints every option given on `cmd` but those in `skip` (the outputs and what
  /// does not change them), lists the staged files and commits the part.
  void commit(const CLI::App& cmd, const std::set<std::string>& skip) {
    std::vector<std::pair<std::string, std::string>> options = placed_;
    for (const CLI::Option* opt : cmd.get_options()) {
      const std::string name = opt->get_name();
      if (opt->count() == 0 || skip.count(name) || name == "--shard" || name == "--output") continue;
      std::string value;
      for (const auto& r : opt->results()) value += r + '\x1f';
      options.emplace_back(name, value);
    }
    io::PartManifest m;
    m.command = command_;
    m.shard = shard_;
    m.items = items_;
    m.part_items = items_of_shard(items_, shard_);
    m.fingerprint = io::options_fingerprint(options);
    io::commit_part(run_, std::move(m));
  }

 private:
  std::string command_;
  Shard shard_;
  io::OutputRun run_;
  std::vector<std::string> items_;
  std::vector<std::pair<std::string, std::string>> placed_;
};

/// The value of --sequences: "all" (the SSSS/ folders of --points) or a comma list; refused
/// together with --sequence (`sequence`, one sequence) or when it names none.
inline std::vector<std::string> sequence_list(const std::string& sequences, const std::string& points,
                                              const std::string& sequence) {
  if (!sequence.empty()) throw std::invalid_argument("--sequence and --sequences exclude each other");
  const std::vector<std::string> all = sequences == "all" ? io::cloud_sequences(points) : split_list(sequences);
  if (all.empty()) throw std::invalid_argument("--sequences: no sequence given");
  return all;
}

/// Where a command over a list of sequences (`detect`, `render`, `run` with --sequences)
/// writes: one run's output folder, staged as one io::OutputRun, or with --shard the part
/// folder of this shard's items.
class ListOutput {
 public:
  ListOutput(const std::string& command, const std::string& shard_text, const std::string& output) : output_(output) {
    if (!shard_text.empty()) part_.emplace(command, shard_text, output);
    else runs_.for_folder(output);
  }

  /// The items this process does: all of them, or the shard's.
  std::vector<std::string> items(const std::vector<std::string>& all) { return part_ ? part_->items(all) : all; }
  /// The staging folder of the output.
  std::string staging() { return part_ ? part_->staging() : runs_.for_folder(output_)->staging(); }
  /// Where to write a side output such as --video (empty stays empty): inside the part with
  /// --shard, else staged beside where it goes.
  std::string stage(const std::string& path, const std::string& option) {
    if (path.empty()) return path;
    return part_ ? part_->staged(path, option) : runs_.stage_file(path);
  }
  /// Commits the part (fingerprinting `cmd`'s options but `skip`) or the whole run.
  void commit(const CLI::App& cmd, const std::set<std::string>& skip) {
    if (part_) part_->commit(cmd, skip);
    else runs_.commit_all();
  }
  /// " part I/N" for a shard, else "": for the summary line.
  std::string which() const { return part_ ? " part " + part_->shard().text() : ""; }

 private:
  std::string output_;
  std::optional<ShardPart> part_;
  io::OutputRuns runs_;
};

}  // namespace mot3d::cli
