// A part of a sharded run (`--shard I/N`): the folder one of N processes wrote, with a
// manifest that says which job it belongs to, so that `mot3d merge` can check that the parts
// belong together and that none is missing or given twice before it combines them into the
// files one run writes. The manifest is moved into place last: a part folder without it is
// one whose process did not finish.
#pragma once

#include "mot3d/shard.hpp"

#include <functional>
#include <string>
#include <vector>

namespace mot3d::io {

class OutputRun;

/// File name of the manifest inside a part folder.
inline constexpr const char* kPartManifestName = "mot3d-part.json";

struct PartManifest {
  std::string command;                  ///< "track", "detect", "render", "run", "eval"
  Shard shard;
  std::vector<std::string> items;       ///< the whole job's ordered work list (sequences)
  std::vector<std::string> part_items;  ///< this part's items: items_of_shard(items, shard)
  std::string fingerprint;              ///< options that must agree between parts (options_fingerprint)
  std::vector<std::string> files;       ///< the part's files, relative to its folder, sorted
};

/// A short, stable digest (16 hex digits, FNV-1a 64) of `key=value` lines: parts whose
/// options differ in anything that changes the output get different fingerprints.
std::string options_fingerprint(const std::vector<std::pair<std::string, std::string>>& options);

/// Lists the files staged in `run`, writes the manifest (with `manifest.files` filled in)
/// beside them and commits the run, the manifest last.
void commit_part(OutputRun& run, PartManifest manifest);

/// Reads PART/mot3d-part.json; throws std::runtime_error when the folder has none ("not a
/// finished part") and ParseError for a damaged one.
PartManifest read_part_manifest(const std::string& part_folder);

/// Checks that `parts` (read from `folders`) are the N parts of one job, each once: the same
/// command, N, item list and fingerprint, every shard index present, no index twice. Throws
/// std::invalid_argument with one message naming the folders concerned.
void check_parts(const std::vector<std::string>& folders, const std::vector<PartManifest>& parts);

/// Writes the files of a merged output that no part holds (e.g. a table over every item),
/// into `run` before it is committed; `parts` are the checked manifests in shard order.
using MergeFinish = std::function<void(OutputRun& run, const std::vector<PartManifest>& parts)>;

/// Reads and checks the parts (read_part_manifest, check_parts), then copies every part's
/// files into `output` through one io::OutputRun, calls `finish` (when given) and commits:
/// nothing under a final name unless every file of every part was copied. A file that two
/// parts hold is refused. Returns the checked manifests in shard order.
std::vector<PartManifest> merge_part_files(const std::vector<std::string>& folders, const std::string& output,
                                           const MergeFinish& finish = {});

}  // namespace mot3d::io
