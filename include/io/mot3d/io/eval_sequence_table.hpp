// The folder of `mot3d eval --each-sequence DIR`: every sequence evaluated on its own, its
// report in DIR/SSSS.json (the `mot3d eval --json` schema), and DIR/sequences.txt, a table of
// all of them. The table is built from the SSSS.json files, by one run and by `mot3d merge` of
// its --shard parts alike, so that both write the same bytes.
#pragma once

#include <string>
#include <vector>

namespace mot3d::io {

/// File name of the table inside the folder.
inline constexpr const char* kEvalSequenceTableName = "sequences.txt";

/// "0000.json": the one-sequence report of sequence `sequence`.
std::string eval_sequence_file_name(const std::string& sequence);

/// The table of the reports folder/SSSS.json of `sequences` (in that order): one row per
/// sequence and class (sAMOTA, AMOTA, MOTA, MOTP, HOTA, DetA, AssA, recall as fractions with
/// four decimals, "-" where undefined; IDS). Throws ParseError for a missing or damaged
/// report, or one that is not of that one sequence.
std::string eval_sequence_table(const std::string& folder, const std::vector<std::string>& sequences);

/// Writes eval_sequence_table(folder, sequences) into folder/sequences.txt (atomically).
void write_eval_sequence_table(const std::string& folder, const std::vector<std::string>& sequences);

}  // namespace mot3d::io
