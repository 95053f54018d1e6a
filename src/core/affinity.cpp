#include "affinity.hpp"

#include "motion/seed_models.hpp"
#include "mot3d/footprint.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace mot3d {

using motion::MeasMat;
using motion::MeasVec;

double size_affinity(const Eigen::Vector3d& a, const Eigen::Vector3d& b, SizeAffinityForm form) {
  double p = form == SizeAffinityForm::Product ? 1.0 : 0.0;
  for (int i = 0; i < 3; ++i) {
    const double s = a(i) + b(i);
    const double r = s > 0 ? std::abs(a(i) - b(i)) / s : 0.0;
    p = form == SizeAffinityForm::Product ? p * r : p + r;
  }
  return -p;
}

namespace {

double half_mahalanobis(const MeasVec& y, const MeasMat& S) {
  const Eigen::LLT<MeasMat> llt(S);
  return -0.5 * y.dot(llt.solve(y));
}

}  // namespace

double position_affinity(const motion::Ekf& predicted, const MeasVec& z, const MeasMat& R) {
  return half_mahalanobis(motion::innovation(z, predicted.measurement()), predicted.innovation_covariance(R));
}

bool outside_footprint_gate(const Tracklet& t, const Detection& d, double gate_speed) {
  if (!(gate_speed > 0)) return false;
  const double reach = 0.5 * std::hypot(t.size.x(), t.size.y()) + gate_speed * std::abs(t.predicted_dt);
  const double dx = d.box.x - t.predicted.x()(0), dy = d.box.y - t.predicted.x()(1);
  return dx * dx + dy * dy > reach * reach;
}

AffinityTerms detection_affinity(const Tracklet& t, const Detection& d, const MeasMat& R, bool use_size,
                                 const ClassConfig& cfg) {
  AffinityTerms a;
  if (outside_footprint_gate(t, d, cfg.footprint_gate_speed)) {  // infeasible whatever the rest says
    a.position = -std::numeric_limits<double>::infinity();
    return a;
  }
  const bool giou_position = cfg.position_affinity == PositionAffinity::Giou;
  const double giou = giou_position || cfg.giou_weight > 0 ? giou_3d(t.box_of(t.predicted), d.box) : 1.0;
  if (!giou_position) a.position = position_affinity(t.predicted, measurement_of(d.box, t.predicted.kind()), R);
  else if (giou > cfg.position_giou_min) a.position = cfg.position_giou_scale * (giou - 1.0);
  else a.position = -std::numeric_limits<double>::infinity();  // gated: below any gate
  if (use_size) a.size = size_affinity(t.size, Eigen::Vector3d(d.box.l, d.box.w, d.box.h), cfg.size_form);
  if (cfg.giou_weight > 0) a.overlap = cfg.giou_weight * (giou - 1.0);
  return a;
}

BoxExtent largest_extent(const std::vector<const Detection*>& detections) {
  BoxExtent e;
  for (const Detection* d : detections) {
    e.half_diagonal = std::max(e.half_diagonal, 0.5 * std::hypot(d->box.l, d->box.w));
    e.volume = std::max(e.volume, d->box.l * d->box.w * d->box.h);
  }
  return e;
}

namespace {
double lambda_max_xy(const MeasMat& S) {
  const double a = S(0, 0), b = S(0, 1), c = S(1, 1);
  return 0.5 * (a + c) + std::sqrt(0.25 * (a - c) * (a - c) + b * b);
}

// Pairs whose centres are D metres apart, D beyond both footprints' half-diagonals, do not
// overlap: GIoU = U / C - 1 with the union U <= V_a + V_max and the enclosing volume
// C >= rho * D * h (the hull holds the triangle from the inscribed disc of a's footprint,
// radius rho = min(l, w) / 2, to the other centre; the joint height is >= h).
double giou_candidate_radius(const Box3D& a, double min_giou, const BoxExtent& largest) {
  const double volume = a.l * a.w * a.h;
  if (!(volume > 0)) return 0.0;  // giou_3d is -1 against every box: nothing passes
  const double apart = 0.5 * std::hypot(a.l, a.w) + largest.half_diagonal;
  if (min_giou >= 0) return apart;  // disjoint boxes have GIoU < 0
  return std::max(apart, (volume + largest.volume) / ((1.0 + min_giou) * 0.5 * std::min(a.l, a.w) * a.h));
}
}  // namespace

double candidate_radius(const Tracklet& t, const MeasMat& R, const ClassConfig& cfg, const BoxExtent& largest) {
  const double gate = cfg.gate_log_affinity;
  if (cfg.position_affinity == PositionAffinity::Mahalanobis)  // -d^2/2 <= -|dxy|^2 / (2 lambda_max)
    return std::sqrt(2.0 * std::abs(gate) * lambda_max_xy(t.predicted.innovation_covariance(R)));
  // Passing needs GIoU > position_giou_min and s (GIoU - 1) > gate.
  const double min_giou = std::max(cfg.position_giou_min, 1.0 + gate / cfg.position_giou_scale);
  if (min_giou <= -1.0) return std::numeric_limits<double>::infinity();
  return giou_candidate_radius(t.box_of(t.predicted), min_giou, largest);
}

bool time_compatible(const Tracklet& a, const Tracklet& b) {
  return a.tail_frame < b.head_frame || b.tail_frame < a.head_frame;
}

AffinityTerms tracklet_affinity(const Tracklet& a, const Tracklet& b, const ProcessNoise& q, bool use_size) {
  const Tracklet& first = a.tail_frame < b.head_frame ? a : b;
  const Tracklet& later = a.tail_frame < b.head_frame ? b : a;
  const double gap = later.head_time - first.tail_time;  // seconds, > 0
  return tracklet_affinity_from(first, later, first.tail.predicted(gap, q), later.head.predicted(-gap, q), use_size);
}

bool forward_may_pass_gate(const Tracklet& later, const motion::Ekf& forward, double gate) {
  const MeasMat S = forward.P().topLeftCorner<4, 4>() + later.head.P().topLeftCorner<4, 4>();
  const double dx = later.head.x()(0) - forward.x()(0), dy = later.head.x()(1) - forward.x()(1);
  return -0.5 * (dx * dx + dy * dy) / lambda_max_xy(S) > gate;
}

AffinityTerms tracklet_affinity_from(const Tracklet& first, const Tracklet& later, const motion::Ekf& forward,
                                     const motion::Ekf& backward, bool use_size, SizeAffinityForm form) {
  const MeasMat S_fwd = forward.P().topLeftCorner<4, 4>() + later.head.P().topLeftCorner<4, 4>();
  const MeasMat S_bwd = backward.P().topLeftCorner<4, 4>() + first.tail.P().topLeftCorner<4, 4>();
  AffinityTerms t;
  t.position = half_mahalanobis(motion::innovation(later.head.measurement(), forward.measurement()), S_fwd) +
               half_mahalanobis(motion::innovation(first.tail.measurement(), backward.measurement()), S_bwd);
  if (use_size) t.size = size_affinity(first.size, later.head_size, form);
  return t;
}

namespace {
// Pose residual a - b; seed-model headings as the seed code holds them, unwrapped.
MeasVec pose_residual(const motion::Ekf& a, const motion::Ekf& b) {
  if (!motion::is_seed(a.kind())) return motion::innovation(a.measurement(), b.measurement());
  MeasVec y = a.measurement() - b.measurement();
  y(motion::MYAW) = motion::seed_camera_yaw(a.x()(motion::MYAW)) - motion::seed_camera_yaw(b.x()(motion::MYAW));
  return y;
}
}  // namespace

AffinityTerms mean_velocity_affinity(const Tracklet& first, const Tracklet& later, const ProcessNoise& q,
                                     bool use_size, SizeAffinityForm form, double gate) {
  const double gap = later.head_time - first.tail_time;  // seconds, > 0
  motion::Ekf forward = first.tail;
  forward.set_rates(first.mean_rates());
  forward.predict_state(gap, q);
  AffinityTerms t;
  t.position = half_mahalanobis(pose_residual(forward, later.head), later.head.P().topLeftCorner<4, 4>());
  if (t.position <= gate) return t;  // the backward term can only lower it
  motion::Ekf backward = later.head;
  backward.set_rates(-later.mean_rates());
  backward.predict_state(gap, q);
  t.position += half_mahalanobis(pose_residual(backward, first.tail), first.tail.P().topLeftCorner<4, 4>());
  if (use_size) t.size = size_affinity(first.size, later.head_size, form);
  return t;
}

bool may_pass_gate(const motion::Ekf& predicted, const MeasMat& R, double dx, double dy, double gate) {
  const MeasMat S = predicted.innovation_covariance(R);
  const double a = S(0, 0), b = S(0, 1), c = S(1, 1);
  const double lambda_max = 0.5 * (a + c) + std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  return -0.5 * (dx * dx + dy * dy) / lambda_max > gate;
}

}  // namespace mot3d
