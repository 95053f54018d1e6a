// Reader of the evaluator's JSON report (`mot3d eval --json`), keeping what plots need:
// the recall sweep, HOTA over alpha and the per-sequence results of every class.
#pragma once

#include <string>
#include <vector>

namespace mot3d::io {

/// One score threshold of the recall sweep (fractions; MOTP NaN where nothing matched).
struct EvalRecallPoint {
  double threshold = 0, recall_point = 0, recall = 0, smota = 0, mota = 0, motp = 0;
  long tp = 0, fp = 0;  ///< boxes with score >= threshold
};

struct EvalSequence {
  std::string name;
  double mota = 0, motp = 0, recall = 0, hota = 0, deta = 0, assa = 0;
  long ids = 0;
};

struct EvalClass {
  std::string name;  ///< "car", "pedestrian", ...
  double samota = 0, amota = 0, hota = 0;
  std::vector<EvalRecallPoint> recall_points;
  std::vector<double> alpha, hota_alpha, deta_alpha, assa_alpha;  ///< same length
  std::vector<EvalSequence> sequences;
};

struct EvalResults {
  std::string path;
  std::vector<EvalClass> classes;
  const EvalClass* find(const std::string& class_name) const;
};

/// Throws ParseError ("path:0: message") for a missing file, bad JSON or missing keys;
/// fractions outside [-inf, 1] (MOTA may be negative) are rejected.
EvalResults read_eval_json(const std::string& path);

}  // namespace mot3d::io
