// Internal form of one sequence for one class: the reference's loading and ignore
// rules applied once, and each frame's IoU pairs computed once for all passes.
#pragma once

#include "mot3d/eval.hpp"

#include <vector>

namespace mot3d::eval::detail {

struct GtBox {
  int object = -1;      ///< index into SequenceData::gt
  int track_id = -1;
  int trajectory = -1;  ///< index into PreparedSequence::trajectory_ids
  bool ignored = false; ///< neutral class, truncated or too occluded
  PreparedBox box;
};

struct TrkBox {
  int object = -1;      ///< index into SequenceData::results
  int track = -1;       ///< index into PreparedSequence::tracks
  int track_id = -1;
  bool ignorable = false;  ///< neutral class, too small or mostly inside a DontCare region
  bool valid = false;      ///< matched in some pass so far (sticky, as the reference)
  /// Left out of HOTA: [0] all boxes (ignored in pass 0), [1] best-MOTA threshold
  /// (below it, or ignored in the final pass).
  bool hota_excluded[2] = {false, false};
  PreparedBox box;
};

/// A GT/result pair with IoU > 0; cost = 1 - IoU as the reference computes it.
struct Pair {
  int g = 0, t = 0;
  double iou = 0, cost = 1;
  bool gated = false;   ///< cost <= 1 - threshold
};

struct Frame {
  int slot = 0;             ///< frame number (slot index) this entry stands for
  std::vector<GtBox> gt;
  std::vector<TrkBox> trk;
  std::vector<Pair> pairs;  ///< sorted by g, then t
};

struct Track {
  int id = -1;
  std::vector<double> scores;  ///< per box, frame then file order (pass 0 input)
  double score = 0;            ///< the average stored on every box after the last pass
  bool averaged = false;
  bool active = true;          ///< survives the current pass's threshold
};

struct PreparedSequence {
  std::string name;
  long nominal_slots = 0;      ///< seqmap frame slots (FAR / MODP divisor)
  long frame_slots = 0;        ///< evaluated frame slots 0 .. frame_slots-1
  std::vector<Frame> frames;   ///< only the slots holding boxes, in slot order (the others are empty)
  std::vector<Track> tracks;
  std::vector<int> trajectory_ids;  ///< GT track id per trajectory, first-appearance order
  long gt_total = 0;           ///< loaded GT boxes (class family, not DontCare)
  long tracker_total = 0;      ///< loaded result boxes
  long tracker_beyond = 0;     ///< result boxes in frames past the evaluated slots
};

/// Applies the loading rules of the class family; throws ParseError on duplicate
/// (frame, track id) result lines or negative track ids other than -1.
PreparedSequence prepare_sequence(const SequenceData& data, const EvalOptions& options);

}  // namespace mot3d::eval::detail
