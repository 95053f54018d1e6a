// Cross-validation of tracker candidates on a KITTI-layout dataset: folds (one sequence, or one
// group of sequences, held out), the class x IoU cells every candidate is scored at, and the
// report built from each candidate's per-sequence results.
//
// The tracker is online and sequences are independent, so a candidate is run once per sequence
// and every fold is scored from those results. Scores of a fold come from evaluating its
// sequences together, as one split (the KITTI protocol's score thresholds depend on every
// sequence of the evaluated split): a held-out fold, its complement ("train" side, for the
// `selected` row) and all sequences ("pooled") are each one evaluation.
#pragma once

#include "mot3d/eval.hpp"
#include "mot3d/eval/crossval_stats.hpp"

#include <string>
#include <utility>
#include <vector>

namespace mot3d::eval {

/// One class at one 3D IoU threshold.
struct CrossvalCell {
  Category category = Category::Car;
  double iou = 0.25;
};
/// "Car@0.7".
std::string cell_name(const CrossvalCell& cell);
/// Car at 0.25, 0.5 and 0.7; Pedestrian and Cyclist at 0.25 and 0.5.
std::vector<CrossvalCell> box_quality_cells();
/// "Car@0.7" (or "car@0.7") -> cell; throws std::invalid_argument naming `argument`.
CrossvalCell parse_cell(const std::string& text, const std::string& argument);

struct CrossvalFold {
  std::string name;                    ///< the sequence, or the group
  std::vector<std::string> sequences;  ///< held out together
};
std::vector<CrossvalFold> leave_one_sequence_out(const std::vector<std::string>& sequences);
/// `groups`: (sequence, group) lines of a groups file; every group is one fold, in the order of
/// first appearance. Every sequence must be in exactly one group and every grouped sequence
/// must be one of `sequences`; otherwise io::ParseError(source, 0, ...) naming the sequence.
std::vector<CrossvalFold> leave_one_group_out(const std::vector<std::string>& sequences,
                                              const std::vector<std::pair<std::string, std::string>>& groups,
                                              const std::string& source);
/// Lines "SEQUENCE GROUP [anything]"; blank lines and lines starting with # are skipped.
/// Throws io::ParseError(path, line, ...) for a line with one field.
std::vector<std::pair<std::string, std::string>> read_groups_file(const std::string& path);

/// What decides a cross-validation's numbers (apart from the tracker's results themselves).
struct CrossvalSetup {
  std::string gt_dir;                  ///< label_02 folder
  std::vector<std::string> sequences;  ///< every sequence, in order
  std::vector<CrossvalFold> folds;
  bool groups = false;                 ///< folds are groups (leave one group out)
  std::vector<CrossvalCell> cells;
  std::size_t base = 0;                ///< index of the base candidate
  BootstrapOptions bootstrap;
};

/// One candidate's results: `per_sequence[s]` holds the result lines of setup.sequences[s].
struct CandidateResults {
  std::string label;
  std::vector<std::vector<io::KittiObject>> per_sequence;
};

/// The metrics of one evaluation (values in %, IDS a count; MOTA, HOTA and LocA 0 where
/// undefined).
struct FoldScore {
  double samota = 0, mota = 0, ids = 0, hota = 0, loca = 0;
  long gt_counted = 0;
};

/// Mean, worst and spread (max - min) of one metric over a cell's folds.
struct Summary {
  double mean = 0, worst = 0, spread = 0;
};

struct CellReport {
  CrossvalCell cell;
  std::vector<int> folds;           ///< indices into setup.folds that count for this cell
  std::vector<FoldScore> held_out;  ///< one per entry of `folds`
  Summary samota, mota, ids, hota, loca;  ///< ids: worst = highest
  FoldScore pooled;                 ///< all sequences evaluated together
  bool has_versus = false;          ///< not for the base
  PairedStats samota_vs_base, hota_vs_base, loca_vs_base;
};

struct CandidateReport {
  std::string label;
  std::vector<CellReport> cells;  ///< in setup.cells order
  bool has_decision = false;      ///< not for the base
  AveragedDifference averaged;    ///< of sAMOTA over the cells
  Decision decision;
};

/// The `selected` row of one cell: for each fold the candidate with the best sAMOTA on the other
/// folds (evaluated together; the earlier candidate on a tie), scored on the held-out fold.
struct SelectedReport {
  std::vector<std::string> picks;  ///< the label picked for each of the cell's folds
  CellReport cell;
};

struct CrossvalReport {
  CrossvalSetup setup;
  std::vector<CandidateReport> candidates;
  std::vector<SelectedReport> selected;  ///< one per cell, with two or more candidates
  std::vector<std::string> warnings;
};

/// Scores every candidate (evaluations run on `jobs` threads; 0: hardware threads). HOTA and
/// LocA are computed at each class's first cell and shared by its other cells. A fold counts
/// for a cell when the base candidate's evaluation of it has counted ground truth of the class.
/// Throws std::invalid_argument for inconsistent input (a candidate without every sequence).
/// `ground_truth`: load_crossval_ground_truth(setup).
CrossvalReport score_crossval(const CrossvalSetup& setup, const std::vector<SequenceData>& ground_truth,
                              const std::vector<CandidateResults>& candidates, int jobs);

/// The ground truth of `setup.sequences` (frames 0 .. max GT frame + 1, as `mot3d eval` reads
/// a sequence list without a seqmap); results empty.
std::vector<SequenceData> load_crossval_ground_truth(const CrossvalSetup& setup);

/// Every number of the report as JSON (stable key order and formatting: the same report gives
/// the same bytes). `header` is stored as the report's "run" object (e.g. the arguments).
std::string crossval_report_json(const CrossvalReport& report, const std::string& header_json);
/// Markdown tables: one row per cell and candidate (and `selected`), then the decisions.
std::string format_crossval_table(const CrossvalReport& report);

}  // namespace mot3d::eval
