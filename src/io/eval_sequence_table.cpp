#include "mot3d/io/eval_sequence_table.hpp"

#include "mot3d/io/atomic_file.hpp"
#include "mot3d/io/errors.hpp"
#include "mot3d/io/eval_json.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace mot3d::io {

namespace {

std::string fraction(double v) {
  char buf[32];
  if (std::isfinite(v)) std::snprintf(buf, sizeof buf, " %8.4f", v);  // AMOTA and MOTA may be far below 0
  else std::snprintf(buf, sizeof buf, " %8s", "-");
  return buf;
}

}  // namespace

std::string eval_sequence_file_name(const std::string& sequence) { return sequence + ".json"; }

std::string eval_sequence_table(const std::string& folder, const std::vector<std::string>& sequences) {
  std::string out =
      "# mot3d eval --each-sequence: every sequence evaluated on its own (its own recall points and best-MOTA "
      "threshold)\n";
  char header[160];
  std::snprintf(header, sizeof header, "%-10s %-10s %8s %8s %8s %8s %8s %8s %8s %8s %6s\n", "sequence", "class",
                "sAMOTA", "AMOTA", "MOTA", "MOTP", "HOTA", "DetA", "AssA", "Recall", "IDS");
  out += header;
  for (const auto& name : sequences) {
    const std::string path = (std::filesystem::path(folder) / eval_sequence_file_name(name)).string();
    const EvalResults r = read_eval_json(path);
    for (const EvalClass& c : r.classes) {
      if (c.sequences.size() != 1 || c.sequences.front().name != name)
        throw ParseError(path, 0, "class '" + c.name + "' is not the report of sequence " + name + " alone");
      const EvalSequence& s = c.sequences.front();
      char head[64];
      std::snprintf(head, sizeof head, "%-10s %-10s", name.c_str(), c.name.c_str());
      char ids[32];
      std::snprintf(ids, sizeof ids, " %6ld", s.ids);
      out += head + fraction(c.samota) + fraction(c.amota) + fraction(s.mota) + fraction(s.motp) + fraction(c.hota) +
             fraction(s.deta) + fraction(s.assa) + fraction(s.recall) + ids + "\n";
    }
  }
  return out;
}

void write_eval_sequence_table(const std::string& folder, const std::vector<std::string>& sequences) {
  write_file_atomic((std::filesystem::path(folder) / kEvalSequenceTableName).string(),
                    eval_sequence_table(folder, sequences));
}

}  // namespace mot3d::io
