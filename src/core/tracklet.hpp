// A tracklet: filter at its tail (last association) and head (birth), bounded
// history, size window and the running sums of the confidence (paper eq. 2).
#pragma once

#include "bounded_history.hpp"
#include "mot3d/config.hpp"
#include "mot3d/types.hpp"
#include "motion/ekf.hpp"

#include <cstdint>

namespace mot3d {

struct HistoryEntry {
  std::int64_t frame = 0;
  double time = 0;  ///< seconds
  Box3D box;        ///< tracking frame
};

struct Tracklet {
  Tracklet(std::int64_t id, Category category, const Detection& det, std::int64_t frame, double time,
           const ClassConfig& cfg, MotionModelKind kind, int history_length);

  std::int64_t id;
  Category category;
  motion::Ekf head, tail;      ///< estimates at the first and at the last associated frame
  std::int64_t head_frame, tail_frame;
  double head_time, tail_time;  ///< seconds
  Eigen::Vector3d head_size;    ///< l, w, h at birth (metres)
  Eigen::Vector3d size;         ///< l, w, h: mean of the last N associated sizes (metres)
  BoundedHistory<Eigen::Vector3d> sizes;
  BoundedHistory<HistoryEntry> history;
  int num_associated = 1;       ///< L
  double sum_exp_affinity = 0;  ///< sum of exp(affinity) over associations after birth
  BoundedHistory<double> recent_exp_affinity;  ///< the last ClassConfig::confidence_window of them
  double confidence = 0;
  double last_score = 0;        ///< score of the last associated detection
  double sum_score = 0;         ///< sum of the associated detections' scores
  motion::StateVec rate_sum;    ///< sum of the filter rates after each association (not at birth)
  int rate_count = 0;           ///< states after the birth one, whose rates are in rate_sum

  /// Mean of the rates over the states after birth (zero before the first association).
  motion::StateVec mean_rates() const;

  // Per-frame scratch, rewritten at every step.
  motion::Ekf predicted;        ///< tail predicted to the current time
  double predicted_dt = 0;      ///< seconds from the last association to the current time
  bool associated_now = false;
  bool born_now = false;
  bool removed = false;         ///< terminated or merged this frame
  int detection_now = -1;

  /// Current estimate: the update if associated this frame, else the prediction.
  const motion::Ekf& current() const { return associated_now ? tail : predicted; }
  Box3D box_of(const motion::Ekf& e) const;
  /// W: frames since birth without an associated detection.
  int missed(std::int64_t frame) const {
    return static_cast<int>(frame - head_frame + 1 - num_associated);
  }
};

/// Measurement z = [x, y, z, yaw] of a box for a filter of `kind` (metres, radians).
motion::MeasVec measurement_of(const Box3D& b, MotionModelKind kind);

/// conf = (sum exp(affinity) / L) * exp(-beta * W / L), in [0, 1] (paper eq. 2).
double tracklet_confidence(double sum_exp_affinity, int L, int W, double beta);
/// The same over the tracklet's last `window` associations once it has more (window > 0):
/// the mean of their exp(affinity), times exp(-beta * W / L).
double tracklet_confidence(const Tracklet& t, int W, double beta, int window);

}  // namespace mot3d
