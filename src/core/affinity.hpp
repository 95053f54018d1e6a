// Affinity Lambda between a tracklet and a detection or another tracklet
// (paper eq. 7-11): position term (log-likelihood-like, -d^2/2 with the Mahalanobis
// distance under S = H P H' + R; for tracklet-detection pairs optionally s * (GIoU - 1)
// instead, ClassConfig::position_affinity) plus size term, plus an optional overlap term
// w * (GIoU - 1) between the predicted box and the detection. Every term is <= 0.
#pragma once

#include "mot3d/types.hpp"
#include "motion/ekf.hpp"
#include "tracklet.hpp"

#include <vector>

namespace mot3d {

struct AffinityTerms {
  double position = 0;  ///< -d^2/2 (Mahalanobis), or s * (GIoU - 1) with PositionAffinity::Giou
                        ///< (-infinity there when GIoU <= ClassConfig::position_giou_min)
  double size = 0;
  double overlap = 0;  ///< ClassConfig::giou_weight * (3D GIoU - 1), 0 when the weight is 0
  double total() const { return position + size + overlap; }
};

/// Product: -(|dl|/(l+l')) * (|dw|/(w+w')) * (|dh|/(h+h')); Sum: -(the same three terms
/// added), for sizes (l, w, h) in metres.
double size_affinity(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                     SizeAffinityForm form = SizeAffinityForm::Product);

/// -d^2/2 of measurement z against the predicted estimate, S = H P H' + R.
double position_affinity(const motion::Ekf& predicted, const motion::MeasVec& z, const motion::MeasMat& R);

/// ClassConfig::footprint_gate_speed: true when the detection's centre is farther from the
/// tracklet's predicted centre than half its footprint diagonal plus gate_speed (m/s) times
/// Tracklet::predicted_dt (bird's-eye view); false when gate_speed is 0.
bool outside_footprint_gate(const Tracklet& t, const Detection& d, double gate_speed);

/// Tracklet (already predicted to the detection time) vs detection, with cfg's position term
/// (Mahalanobis, or position_giou_scale * (GIoU - 1) with pairs at GIoU <= position_giou_min
/// made infeasible), size form and giou_weight (> 0 adds the overlap term). GIoU: of the
/// predicted box (current size) and the detection's box. A pair outside the footprint gate
/// (outside_footprint_gate) gets position -infinity and nothing else.
AffinityTerms detection_affinity(const Tracklet& t, const Detection& d, const motion::MeasMat& R,
                                 bool use_size, const ClassConfig& cfg);

/// Largest footprint half-diagonal (metres) and volume (cubic metres) of a set of boxes.
struct BoxExtent {
  double half_diagonal = 0;
  double volume = 0;
};
BoxExtent largest_extent(const std::vector<const Detection*>& detections);

/// Planar radius (metres) around the tracklet's predicted centre beyond which no detection of
/// at most `largest` extent can pass cfg.gate_log_affinity (an exact bound for either
/// position term; the other terms are <= 0). Infinity when nothing can be excluded.
double candidate_radius(const Tracklet& t, const motion::MeasMat& R, const ClassConfig& cfg,
                        const BoxExtent& largest);

/// Whether `a` ends strictly before `b` starts or vice versa (a pair that overlaps in
/// time cannot be one object).
bool time_compatible(const Tracklet& a, const Tracklet& b);

/// Tracklet vs tracklet (time compatible): the earlier one's tail propagated forward to
/// the later one's head, plus the later one's head propagated backward to the earlier
/// one's tail, each compared under the sum of both covariances; plus tail-vs-head size.
AffinityTerms tracklet_affinity(const Tracklet& a, const Tracklet& b, const ProcessNoise& q,
                                bool use_size);

/// Cheap exact pre-gate: false when the planar distance alone already puts the pair
/// below `gate` (Mahalanobis d^2 >= |dxy|^2 / lambda_max(S_xy)).
/// The same from propagations already made: `forward` = first's tail at later's head
/// time, `backward` = later's head at first's tail time (first ends before later starts).
AffinityTerms tracklet_affinity_from(const Tracklet& first, const Tracklet& later, const motion::Ekf& forward,
                                     const motion::Ekf& backward, bool use_size,
                                     SizeAffinityForm form = SizeAffinityForm::Product);

/// TrackletAffinity::MeanVelocity (seed code): first's tail propagated over the gap with
/// first's mean rates, compared with later's head under later's head covariance only; later's
/// head propagated back with its negated mean rates, compared with first's tail under first's
/// tail covariance only; seed-model headings compared as the seed code holds them (no wrap).
/// Stops after the forward term when that alone is at or below `gate`.
AffinityTerms mean_velocity_affinity(const Tracklet& first, const Tracklet& later, const ProcessNoise& q,
                                     bool use_size, SizeAffinityForm form, double gate);

/// Exact cheap bound: false when the forward term alone already puts the pair at or
/// below `gate` (so the whole tracklet affinity is below it too).
bool forward_may_pass_gate(const Tracklet& later, const motion::Ekf& forward, double gate);

bool may_pass_gate(const motion::Ekf& predicted, const motion::MeasMat& R, double dx, double dy,
                   double gate);

}  // namespace mot3d
