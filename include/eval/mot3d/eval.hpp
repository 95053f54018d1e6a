// KITTI 3D MOT evaluation: CLEAR MOT, AB3DMOT's sAMOTA/AMOTA/AMOTP and HOTA.
//
// Reproduces AB3DMOT's scripts/KITTI/evaluate.py (3D IoU matching) number for number,
// including its quirks (track-score re-averaging drift, sticky "matched" flag, N+1 frame
// slots per seqmap entry); see docs/eval.md for every rule. Boxes stay in KITTI
// camera coordinates (IoU in the x-z plane, y down), exactly as the reference.
#pragma once

#include "mot3d/eval/iou.hpp"
#include "mot3d/io/errors.hpp"
#include "mot3d/io/kitti.hpp"
#include "mot3d/types.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace mot3d::eval {

/// Options of one evaluation: one class family at one 3D IoU threshold.
struct EvalOptions {
  /// Car (Van neutral), Pedestrian (Person_sitting neutral) or Cyclist.
  Category category = Category::Car;
  double iou_threshold = 0.25;  ///< match when IoU >= this, in (0, 1]
  int max_truncation = 0;       ///< GT with truncation above this is ignored
  int max_occlusion = 2;        ///< GT with occlusion above this is ignored
  double min_height_px = 25;    ///< unmatched results with |y2-y1| <= this (pixels) are ignored
  /// Recompute track averages from the previous pass's averages every pass, as the
  /// reference does (its floating-point drift changes the published numbers).
  bool reproduce_score_drift = true;
  bool compute_hota = true;
  /// Keep per-frame matches of the final (best-MOTA) pass in SequenceResult::frames.
  bool record_matches = false;
  /// CLEAR MOT continuity (Bernardin & Stiefelhagen 2008): a GT/track pair matched in the
  /// previous frame stays matched while its IoU passes the threshold, before the optimal
  /// matching of the rest. Off by default, because the reference evaluator does not do it.
  bool keep_previous_matches = false;
  /// Region filter, off at 0 (the KITTI protocol): GT boxes whose bottom-face centre lies
  /// farther than this (metres, horizontally: sqrt(x^2 + z^2) in the file's camera axes,
  /// i.e. from the origin of the frame the boxes are written in) are ignored like occluded
  /// GT, and unmatched results out there are ignored like results in a DontCare region, so
  /// nothing beyond it counts as TP, FP or FN.
  double max_range_m = 0;
  /// The same for a bearing, off at 0: boxes whose centre lies more than this (degrees)
  /// to either side of the camera's optical axis (|atan2(x, z)|, the file's camera axes) or
  /// behind it. Labels that exist only in a camera's view (KITTI's, the simulator's 90
  /// degrees) leave a 360 degree tracker's results beside and behind it unmatched.
  double max_bearing_deg = 0;
};

/// Ground truth and results of one sequence, as read from the KITTI files.
struct SequenceData {
  std::string name;                  ///< e.g. "0000"
  int first_frame = 0;               ///< seqmap field 3
  int last_frame = 0;                ///< seqmap field 4 (read as inclusive, like the reference)
  std::vector<io::KittiObject> gt;   ///< label_02 lines, file order
  std::vector<io::KittiObject> results;  ///< result lines, file order
  std::string results_source;        ///< file name for error messages
};

/// CLEAR MOT and KITTI counts of one pass (or one sequence of the final pass).
struct ClearMot {
  double threshold = -10000;   ///< track-score threshold of the pass
  double recall_point = 1;     ///< r of sMOTA
  double smota = 0, mota = 0, motp = 0, moda = 0, modp = 0, motal = 0;
  double recall = 0, precision = 0, f1 = 0, far = 0;  ///< FAR: FP per frame slot
  double mt = 0, pt = 0, ml = 0;  ///< fractions of counted GT trajectories
  long tp = 0;                 ///< matched pairs, ignored TPs included (as the reference)
  long fp = 0, fn = 0, ids = 0, frag = 0;
  long ignored_tp = 0, ignored_fn = 0;
  long gt_counted = 0;         ///< non-ignored GT boxes (MOTA denominator)
  long gt_ignored = 0;
  long tracker_boxes = 0;      ///< result boxes that survive the threshold
  long tracker_ignored = 0;
  long mt_count = 0, pt_count = 0, ml_count = 0;
  long gt_trajectories = 0;    ///< all GT trajectories of the class family
  long gt_trajectories_ignored = 0;  ///< trajectories ignored in every appearance
};

/// HOTA (Luiten et al. 2020) with 3D IoU similarity; alpha = 0.05, 0.10, ..., 0.95.
constexpr int kHotaAlphas = 19;
struct Hota {
  double hota = 0, deta = 0, assa = 0, loca = 0;    ///< means over alpha
  double detre = 0, detpr = 0, assre = 0, asspr = 0;
  std::array<double, kHotaAlphas> alpha{}, hota_a{}, deta_a{}, assa_a{}, loca_a{};
  std::array<double, kHotaAlphas> detre_a{}, detpr_a{}, assre_a{}, asspr_a{};
  std::array<long, kHotaAlphas> tp_a{}, fn_a{}, fp_a{};
  long gt_dets = 0, tracker_dets = 0;
};

/// One GT box of a frame in the final pass (for debuggers and visualisers).
struct GtMatch {
  int object = -1;          ///< index into SequenceData::gt
  int track_id = -1;
  int tracker = -1;         ///< index into FrameMatches::tracker, -1 if missed
  double iou = 0;           ///< IoU of the match
  bool ignored = false;     ///< neutral class, truncated or too occluded: neither TP nor FN
  bool id_switch = false;   ///< an IDS is counted at this appearance
  bool fragmentation = false;  ///< a FRAG is counted at this appearance
};

/// One result box of a frame.
struct TrackerMatch {
  int object = -1;          ///< index into SequenceData::results
  int track_id = -1;
  double score = 0;         ///< track score (average) used by the final pass
  bool below_threshold = false;  ///< its track was removed by the score threshold
  int gt = -1;              ///< index into FrameMatches::gt, -1 if unmatched
  bool ignored = false;     ///< unmatched but neutral (class, height, DontCare): not an FP
  bool false_positive = false;
};

struct FrameMatches {
  int frame = 0;
  std::vector<GtMatch> gt;
  std::vector<TrackerMatch> tracker;
};

struct SequenceResult {
  std::string name;
  ClearMot clear;   ///< final pass restricted to this sequence
  Hota hota;        ///< all result boxes
  Hota hota_at_best;  ///< result tracks at or above the best-MOTA threshold
  std::vector<FrameMatches> frames;  ///< only with EvalOptions::record_matches
};

/// Everything about one class at one IoU threshold.
struct ClassResult {
  Category category = Category::Car;
  double iou_threshold = 0.25;
  double samota = 0, amota = 0, amotp = 0;  ///< sums over recall points / 40
  std::vector<ClearMot> recall_points;      ///< passes 1..K in order
  double best_threshold = -10000, best_recall_point = 1;
  ClearMot best;                            ///< final pass at the best-MOTA threshold
  Hota hota;                                ///< all result boxes (no score threshold)
  Hota hota_at_best;                        ///< tracks at or above best_threshold
  long gt_total = 0;                        ///< GT boxes loaded for the class family
  long gt_trajectories = 0, tracker_total = 0, tracker_trajectories = 0;
  std::vector<SequenceResult> sequences;
};

/// Evaluates one class. Throws std::invalid_argument for bad options and
/// mot3d::io::ParseError for inconsistent results (a track id twice in one frame).
ClassResult evaluate_class(const std::vector<SequenceData>& sequences, const EvalOptions& options);

/// Mean over the classes of the fractions, sums of the counts ("all" row).
struct OverallRow {
  double samota = 0, amota = 0, amotp = 0, mota = 0, motp = 0;
  double hota = 0, deta = 0, assa = 0, loca = 0;
  long ids = 0, frag = 0, fp = 0, fn = 0, tp = 0;
};
OverallRow overall_row(const std::vector<ClassResult>& classes);

// ---- KITTI folders ------------------------------------------------------------------

struct SeqmapEntry {
  std::string name;
  int first_frame = 0, last_frame = 0;
};
/// `SSSS empty 000000 NNNNNN` lines; throws ParseError(path:line) when malformed.
std::vector<SeqmapEntry> read_seqmap(const std::string& path);

struct KittiEvalRequest {
  std::string gt_dir;          ///< label_02 folder (SSSS.txt)
  std::string results_dir;     ///< tracker output folder (SSSS.txt)
  std::vector<Category> categories = {Category::Car};
  double iou_threshold = 0.25;
  std::vector<std::string> sequences;  ///< explicit list (frame counts from the GT)
  std::string seqmap;                  ///< or a seqmap file; neither: every GT file
  bool compute_hota = true;
  bool record_matches = false;
  bool reproduce_score_drift = true;
  bool keep_previous_matches = false;  ///< see EvalOptions
  int max_occlusion = 2;               ///< see EvalOptions (2: the reference)
  double max_range_m = 0;              ///< see EvalOptions (0: no region filter)
  double max_bearing_deg = 0;          ///< see EvalOptions (0: no bearing filter)
};

struct EvalReport {
  double iou_threshold = 0.25;
  std::vector<std::string> sequences;
  std::vector<ClassResult> classes;
  std::optional<OverallRow> overall;  ///< when several classes were evaluated
  std::vector<std::string> warnings;  ///< e.g. missing result files
};

/// Reads the folders and evaluates every requested class. A missing result file is an
/// empty sequence (with a warning); a missing GT file or a malformed line throws.
/// Without a seqmap, a sequence's frame count N is max GT frame + 1 (read like a seqmap
/// entry, so frames 0..N are evaluated).
EvalReport evaluate_kitti(const KittiEvalRequest& request);
/// The ordered sequence names the request evaluates (the seqmap's, the listed ones, or every
/// GT file), without reading the label and result files.
std::vector<std::string> kitti_sequence_names(const KittiEvalRequest& request);
/// Evaluates each of `names` (names of kitti_sequence_names, in any order) on its own, as
/// evaluate_kitti would evaluate a request of that one sequence (with the seqmap's frame range):
/// its own recall points and best-MOTA threshold. One report per name, in the order given.
std::vector<EvalReport> evaluate_kitti_each(const KittiEvalRequest& request, const std::vector<std::string>& names);
/// The sequences as evaluate_kitti reads them (for callers that evaluate several
/// classes or thresholds on the same data).
std::vector<SequenceData> load_kitti_sequences(const KittiEvalRequest& request,
                                               std::vector<std::string>* warnings);

/// Human-readable summary in the style of the reference's summary file.
std::string format_report(const EvalReport& report, bool per_sequence = true);
/// Markdown table rows, one per class (+ "all"), values in %: label | class | sAMOTA |
/// AMOTA | AMOTP | MOTA | IDS | FRAG | FP | FN | HOTA. With `header`, the header lines first.
std::string format_markdown_rows(const EvalReport& report, const std::string& label, bool header);
/// Every metric as JSON text.
std::string report_to_json(const EvalReport& report);
/// report_to_json written atomically.
void write_report_json(const std::string& path, const EvalReport& report);

}  // namespace mot3d::eval
