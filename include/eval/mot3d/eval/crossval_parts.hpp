// A cross-validation split into shards: the run's description (what decides its numbers), the
// ordered (candidate x sequence) work list, and the parts that shards write and a merge combines.
//
// A part is one JSON file: its shard I/N, the run's description and fingerprint, the full
// ordered item list, and the KITTI result text of each item the shard owns
// (mot3d::Shard::owns, round robin over the list). Merging checks that the parts are of one run
// (same fingerprint), one shard count, each shard once and every item present, and hands the
// items back in list order; the report built from them is the one a single run builds.
#pragma once

#include "mot3d/eval/crossval.hpp"
#include "mot3d/shard.hpp"

#include <string>
#include <vector>

namespace mot3d::eval {

/// One candidate: a tracker configuration (YAML text of the whole configuration) or a folder
/// of existing results (SSSS.txt).
struct CrossvalCandidateSpec {
  std::string label;
  std::string config_yaml;  ///< tracker candidate
  std::string results_dir;  ///< result-folder candidate
  bool is_results() const { return !results_dir.empty(); }
};

/// Everything a run's numbers depend on: the scoring setup, the candidates and the tracker's
/// inputs. Not the shard, the output or the thread count.
struct CrossvalRun {
  CrossvalSetup setup;
  std::vector<CrossvalCandidateSpec> candidates;
  std::string detections, calib, poses;  ///< folders; calib and poses may be empty
  double frame_rate = 10.0;              ///< Hz
};

std::string crossval_run_json(const CrossvalRun& run);
/// Throws io::ParseError(source, 0, ...) for a description that is not one.
CrossvalRun crossval_run_from_json(const std::string& text, const std::string& source);
/// 16 hex digits: FNV-1a (64 bit) of crossval_run_json(run).
std::string crossval_fingerprint(const CrossvalRun& run);

/// The work list: item k = candidate k / S, sequence k % S (S sequences), candidate-major.
struct CrossvalItem {
  std::size_t candidate = 0, sequence = 0;
};
std::vector<CrossvalItem> crossval_items(const CrossvalRun& run);

struct CrossvalPart {
  Shard shard;
  CrossvalRun run;
  std::string fingerprint;
  /// The KITTI result text of each owned item, by item index (ascending).
  std::vector<std::pair<std::size_t, std::string>> results;
  std::string path;  ///< where it was read from (messages)
};

/// "crossval-part-I-of-N.json".
std::string crossval_part_file_name(const Shard& shard);
std::string crossval_part_json(const CrossvalPart& part);
/// Throws io::ParseError(path, 0, ...) for a file that is not a part or whose fingerprint does
/// not match its own description.
CrossvalPart read_crossval_part(const std::string& path);
/// Every part file in `dir` (crossval-part-*.json), or `dir` itself when it is a file; throws
/// io::ParseError when there is none.
std::vector<std::string> crossval_part_files(const std::string& dir);

/// The result text of every item, in list order. Throws std::invalid_argument naming the files:
/// a part of another run (fingerprint), of another shard count, a shard given twice, or a
/// missing shard (the missing indices are listed).
std::vector<std::string> merge_crossval_parts(const std::vector<CrossvalPart>& parts);

/// The candidates' results from the item texts (parsed as `mot3d eval` reads a result file).
std::vector<CandidateResults> crossval_candidate_results(const CrossvalRun& run, const std::vector<std::string>& texts);

}  // namespace mot3d::eval
