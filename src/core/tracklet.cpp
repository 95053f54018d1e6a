#include "tracklet.hpp"

#include "motion/seed_models.hpp"

#include <algorithm>
#include <cmath>

namespace mot3d {

motion::MeasVec measurement_of(const Box3D& b, MotionModelKind kind) {
  // The seed models filter the bottom-face height, as the seed code does with KITTI's boxes.
  const double z = motion::is_seed(kind) ? b.z - 0.5 * b.h : b.z;
  return {b.x, b.y, z, b.yaw};
}

Tracklet::Tracklet(std::int64_t id_, Category category_, const Detection& det, std::int64_t frame,
                   double time, const ClassConfig& cfg, MotionModelKind kind, int history_length)
    : id(id_),
      category(category_),
      head(kind, measurement_of(det.box, kind), cfg),
      tail(head),
      head_frame(frame),
      tail_frame(frame),
      head_time(time),
      tail_time(time),
      head_size(det.box.l, det.box.w, det.box.h),
      size(head_size),
      sizes(static_cast<std::size_t>(cfg.size_window)),
      recent_exp_affinity(static_cast<std::size_t>(std::max(cfg.confidence_window, 1))),
      history(static_cast<std::size_t>(history_length)),
      confidence(cfg.birth_confidence_factor * cfg.tau_c),
      last_score(det.score),
      sum_score(det.score),
      rate_sum(motion::StateVec::Zero(head.x().size() - 4)),
      predicted(head) {
  if (det.velocity && cfg.measurement.velocity > 0) {
    head.update_velocity(*det.velocity, cfg.measurement.velocity);
    tail = predicted = head;
  }
  sizes.push(size);
  history.push({frame, time, det.box});
}

Box3D Tracklet::box_of(const motion::Ekf& e) const {
  Box3D b;
  b.x = e.x()(0);
  b.y = e.x()(1);
  b.z = motion::is_seed(e.kind()) ? e.x()(2) + 0.5 * size.z() : e.x()(2);
  b.yaw = e.x()(3);
  b.l = size.x();
  b.w = size.y();
  b.h = size.z();
  return b;
}

motion::StateVec Tracklet::mean_rates() const {
  return rate_count > 0 ? motion::StateVec(rate_sum / rate_count) : motion::StateVec(rate_sum * 0.0);
}

double tracklet_confidence(double sum_exp_affinity, int L, int W, double beta) {
  if (L <= 0) return 0;
  const double c = (sum_exp_affinity / L) * std::exp(-beta * std::max(W, 0) / static_cast<double>(L));
  return std::clamp(c, 0.0, 1.0);
}

double tracklet_confidence(const Tracklet& t, int W, double beta, int window) {
  const int L = t.num_associated;
  const std::size_t n = t.recent_exp_affinity.size();
  if (window <= 0 || L <= window || n < static_cast<std::size_t>(window))
    return tracklet_confidence(t.sum_exp_affinity, L, W, beta);
  double recent = 0;
  for (std::size_t i = n - static_cast<std::size_t>(window); i < n; ++i) recent += t.recent_exp_affinity[i];
  const double c = (recent / window) * std::exp(-beta * std::max(W, 0) / static_cast<double>(L));
  return std::clamp(c, 0.0, 1.0);
}

}  // namespace mot3d
