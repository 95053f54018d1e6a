// Tracker::step: predict, split by confidence, local LAP, global LAP, apply,
// recompute confidence, report. Association runs per class.
#include "mot3d/tracker.hpp"

#include "association/association.hpp"
#include "mot3d/angles.hpp"
#include "mot3d/ego_pose.hpp"
#include "mot3d/footprint.hpp"
#include "mot3d/trace.hpp"
#include "tracklet.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mot3d {


namespace {

void check_detection(const Detection& d, std::size_t i) {
  const Box3D& b = d.box;
  const double v[] = {b.x, b.y, b.z, b.l, b.w, b.h, b.yaw, d.score};
  for (double x : v)
    if (!std::isfinite(x)) throw std::invalid_argument("detection " + std::to_string(i) + ": non-finite value");
  if (b.l < 0 || b.w < 0 || b.h < 0)
    throw std::invalid_argument("detection " + std::to_string(i) + ": negative size");
  if (d.velocity && !d.velocity->allFinite())
    throw std::invalid_argument("detection " + std::to_string(i) + ": non-finite velocity");
}

// Greedy non-maximum suppression on bird's-eye footprints: keeps, best score first, each
// detection that overlaps no kept one by more than `iou`. `ids` stays in frame order.
void suppress_duplicates(const std::vector<Detection>& dets, double iou, std::vector<int>& ids) {
  std::vector<int> order = ids;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return dets[static_cast<std::size_t>(a)].score > dets[static_cast<std::size_t>(b)].score;
  });
  std::vector<int> kept;
  for (int i : order) {
    const Box3D& b = dets[static_cast<std::size_t>(i)].box;
    const bool duplicate = std::any_of(kept.begin(), kept.end(), [&](int k) {
      return bev_iou(dets[static_cast<std::size_t>(k)].box, b) > iou;
    });
    if (!duplicate) kept.push_back(i);
  }
  std::sort(kept.begin(), kept.end());
  ids = std::move(kept);
}

void apply_extension(Tracklet& t, const Detection& d, int det_index, const AffinityTerms& a,
                     std::int64_t frame, double time, const motion::MeasMat& R, SizeUpdate size_update,
                     double velocity_sigma) {
  t.tail = t.predicted;
  t.tail.update(measurement_of(d.box, t.tail.kind()), R);
  if (d.velocity && velocity_sigma > 0) t.tail.update_velocity(*d.velocity, velocity_sigma);
  t.tail_frame = frame;
  t.tail_time = time;
  t.rate_sum += t.tail.rates();
  ++t.rate_count;
  const Eigen::Vector3d measured(d.box.l, d.box.w, d.box.h);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  if (size_update == SizeUpdate::Recursive) {  // the window holds estimated sizes
    for (std::size_t i = 0; i < t.sizes.size(); ++i) mean += t.sizes[i];
    const double n = static_cast<double>(t.sizes.size());
    t.size = (measured + mean) / (n + 1.0);  // (measured + n * mean(window)) / (n + 1)
    t.sizes.push(t.size);
  } else {
    t.sizes.push(measured);
    for (std::size_t i = 0; i < t.sizes.size(); ++i) mean += t.sizes[i];
    t.size = mean / static_cast<double>(t.sizes.size());
  }
  t.sum_score += d.score;
  t.sum_exp_affinity += std::exp(a.total());
  t.recent_exp_affinity.push(std::exp(a.total()));
  ++t.num_associated;
  t.last_score = d.score;
  t.associated_now = true;
  t.detection_now = det_index;
  t.history.push({frame, time, t.box_of(t.tail)});
}

// Merges two time-compatible tracklets into `into` (which stays in the list); the
// older ID and the combined history survive, the later filter carries on.
void merge_into(Tracklet& into, Tracklet& other) {
  Tracklet& first = into.tail_frame < other.head_frame ? into : other;
  Tracklet& later = into.tail_frame < other.head_frame ? other : into;
  Tracklet merged = later;
  merged.id = first.head_frame <= later.head_frame ? first.id : later.id;
  merged.head = first.head;
  merged.head_frame = first.head_frame;
  merged.head_time = first.head_time;
  merged.head_size = first.head_size;
  merged.num_associated = first.num_associated + later.num_associated;
  merged.sum_exp_affinity = first.sum_exp_affinity + later.sum_exp_affinity;
  merged.recent_exp_affinity = first.recent_exp_affinity;
  merged.recent_exp_affinity.append(later.recent_exp_affinity);
  merged.sum_score = first.sum_score + later.sum_score;
  merged.rate_sum = first.rate_sum + later.rate_sum;  // later's birth state adds zero rates
  merged.rate_count = first.rate_count + later.rate_count + 1;
  merged.history = first.history;
  merged.history.append(later.history);
  merged.born_now = false;
  merged.removed = false;
  into = std::move(merged);
  other.removed = true;
}

}  // namespace

struct Tracker::Impl {
  TrackerConfig cfg;
  std::vector<Tracklet> tracks;  // all classes
  std::vector<Detection> world;  // per-frame scratch, reused
  std::vector<int> class_ids;    // per-frame scratch, reused
  std::int64_t next_id = 1;
  bool has_time = false;
  double last_time = 0;
  std::int64_t last_frame = 0;
  double predict_horizon = 0;  // seconds: cfg.predict_dt, or this step's frame period

  // This step's class parameters: the process noise gains the sensor-frame random walk
  // when there is no ego pose.
  std::array<ClassConfig, kNumCategories> step_cfg;
  const ClassConfig& of(Category c) const { return step_cfg[static_cast<std::size_t>(c)]; }

  MotionModelKind model_for(Category c) const {
    const MotionModelKind k = cfg.of(c).motion;
    if (!cfg.ablation.force_cv) return k;
    return k == MotionModelKind::SeedCtrv || k == MotionModelKind::SeedCv ? MotionModelKind::SeedCv
                                                                          : MotionModelKind::CV;
  }

  void hand_over_classes(std::vector<Detection>& dets) const;
  void process_class(Category c, std::int64_t frame, double time, const std::vector<Detection>& dets,
                     const std::vector<int>& det_ids, FrameTrace* trace);
  FrameResult report(std::int64_t frame, double time, const std::optional<EgoPose>& pose) const;
};

Tracker::Tracker(TrackerConfig config) : impl_(std::make_unique<Impl>()) {
  validate(config);
  impl_->cfg = std::move(config);
}
Tracker::~Tracker() = default;
Tracker::Tracker(Tracker&&) noexcept = default;
Tracker& Tracker::operator=(Tracker&&) noexcept = default;

const TrackerConfig& Tracker::config() const { return impl_->cfg; }
std::size_t Tracker::size() const { return impl_->tracks.size(); }
void Tracker::reset() {
  impl_->tracks.clear();
  impl_->has_time = false;
  impl_->next_id = 1;
}

FrameResult Tracker::step(std::int64_t frame, double time, const std::vector<Detection>& detections,
                          const std::optional<EgoPose>& ego_pose) {
  return step(frame, time, detections, ego_pose, nullptr);
}

FrameResult Tracker::step(std::int64_t frame, double time, const std::vector<Detection>& detections,
                          const std::optional<EgoPose>& ego_pose, FrameTrace* trace) {
  Impl& m = *impl_;
  if (!std::isfinite(time)) throw std::invalid_argument("frame time is not finite");
  if (m.has_time && (time <= m.last_time || frame <= m.last_frame))
    throw std::invalid_argument("frames must be strictly increasing: frame " + std::to_string(frame) +
                                " (t=" + std::to_string(time) + " s) after frame " +
                                std::to_string(m.last_frame) + " (t=" + std::to_string(m.last_time) + " s)");
  for (std::size_t i = 0; i < detections.size(); ++i) check_detection(detections[i], i);
  // Detections in the tracking frame: copied (into a reused buffer) only with a pose.
  if (ego_pose) {
    m.world.assign(detections.begin(), detections.end());
    const Eigen::Rotation2Dd turn(ego_pose->yaw);
    for (auto& d : m.world) {
      d.box = to_world(d.box, *ego_pose);
      if (d.velocity) d.velocity = turn * *d.velocity;  // a ground velocity: rotated, not offset
    }
  }

  for (int c = 0; c < kNumCategories; ++c) {
    ClassConfig cc = m.cfg.classes[static_cast<std::size_t>(c)];
    if (!ego_pose) {
      cc.process.position = std::hypot(cc.process.position, cc.process.sensor_frame_position);
      cc.footprint_gate_speed = 0;  // a bound on the object's motion over the ground only
    }
    m.step_cfg[static_cast<std::size_t>(c)] = cc;
  }
  if (trace) {
    trace->clear();
    trace->frame = frame;
    trace->time = time;
  }
  for (auto& t : m.tracks) {
    t.associated_now = t.born_now = t.removed = false;
    t.detection_now = -1;
    const double dt = std::min(time - t.tail_time, m.cfg.max_dt);
    t.predicted = t.tail.predicted(dt, m.of(t.category).process);
    t.predicted_dt = dt;
  }
  if (m.cfg.class_handover_m > 0) {
    if (!ego_pose) m.world.assign(detections.begin(), detections.end());
    m.hand_over_classes(m.world);
  }
  const std::vector<Detection>& world = ego_pose || m.cfg.class_handover_m > 0 ? m.world : detections;
  for (int ci = 0; ci < kNumCategories; ++ci) {
    const Category c = static_cast<Category>(ci);
    std::vector<int>& ids = m.class_ids;
    ids.clear();
    for (std::size_t i = 0; i < world.size(); ++i)
      if (world[i].category == c) ids.push_back(static_cast<int>(i));
    if (m.cfg.detection_nms_iou > 0) suppress_duplicates(world, m.cfg.detection_nms_iou, ids);
    m.process_class(c, frame, time, world, ids, trace);
  }
  // Memory bound: drop tracklets unseen for too long whatever the association said.
  m.tracks.erase(std::remove_if(m.tracks.begin(), m.tracks.end(),
                                [&](const Tracklet& t) {
                                  return t.removed || time - t.tail_time > m.cfg.of(t.category).max_missed_seconds;
                                }),
                 m.tracks.end());
  for (auto& t : m.tracks) {
    const ClassConfig& cc = m.cfg.of(t.category);
    t.confidence = t.born_now ? cc.birth_confidence_factor * cc.tau_c
                              : tracklet_confidence(t, t.missed(frame), cc.beta, cc.confidence_window);
  }
  // predict_dt kOneFramePeriod, unresolved (no frame rate given): the time since the last step.
  m.predict_horizon = m.cfg.predict_dt != TrackerConfig::kOneFramePeriod ? m.cfg.predict_dt
                      : m.has_time                                     ? time - m.last_time
                                                                       : 0.0;
  m.has_time = true;
  m.last_time = time;
  m.last_frame = frame;
  return m.report(frame, time, ego_pose);
}

// A person-sized detection near a confirmed tracklet of the other small class, and near none
// of its own, takes that tracklet's class (TrackerConfig::class_handover_m).
void Tracker::Impl::hand_over_classes(std::vector<Detection>& dets) const {
  const double r = cfg.class_handover_m;
  const auto small = [](Category c) { return c == Category::Pedestrian || c == Category::Cyclist; };
  for (Detection& d : dets) {
    if (!small(d.category)) continue;
    double own = std::numeric_limits<double>::infinity(), other = own;
    for (const Tracklet& t : tracks) {
      if (!small(t.category)) continue;
      const double dist = std::hypot(d.box.x - t.predicted.x()(0), d.box.y - t.predicted.x()(1));
      if (t.category == d.category) own = std::min(own, dist);
      else if (t.confidence > of(t.category).tau_c) other = std::min(other, dist);
    }
    if (other <= r && own > r) d.category = d.category == Category::Pedestrian ? Category::Cyclist : Category::Pedestrian;
  }
}

void Tracker::Impl::process_class(Category c, std::int64_t frame, double time,
                                  const std::vector<Detection>& dets, const std::vector<int>& det_ids,
                                  FrameTrace* trace) {
  const ClassConfig& cc = of(c);
  const motion::MeasMat R = motion::measurement_covariance(cc, model_for(c));
  std::vector<Tracklet*> high, low;
  for (auto& t : tracks) {
    if (t.category != c) continue;
    const bool is_high = cfg.ablation.local_stage && t.confidence > cc.tau_c;
    (is_high ? high : low).push_back(&t);
    if (trace) {
      const motion::Ekf& p = t.predicted;
      trace->tracklets.push_back({t.id, c, is_high, t.confidence, t.box_of(p), p.x(), p.P()});
    }
  }
  CategoryTrace* ct = nullptr;
  if (trace) {
    trace->categories.push_back({});
    ct = &trace->categories.back();
    ct->category = c;
  }
  auto decide = [&](TraceEvent e, std::int64_t id, std::int64_t other, int det, const AffinityTerms& a) {
    if (trace) trace->decisions.push_back({e, c, id, other, det, a.position, a.size});
  };

  std::vector<const Detection*> class_dets;
  for (int i : det_ids) class_dets.push_back(&dets[static_cast<std::size_t>(i)]);

  // 1. Local association: high tracklets <-> detections.
  std::vector<char> used(class_dets.size(), 0);
  for (const Pair& p : local_association(high, class_dets, cc, R, cfg, ct ? &ct->local : nullptr)) {
    const int det = det_ids[static_cast<std::size_t>(p.b)];
    apply_extension(*high[static_cast<std::size_t>(p.a)], dets[static_cast<std::size_t>(det)], det, p.terms,
                    frame, time, R, cc.size_update, cc.measurement.velocity);
    used[static_cast<std::size_t>(p.b)] = 1;
    decide(TraceEvent::LocalMatch, high[static_cast<std::size_t>(p.a)]->id, -1, det, p.terms);
  }
  if (ct) {
    for (auto& l : ct->local.col_labels) l.value = det_ids[static_cast<std::size_t>(l.value)];  // frame index
  }

  // 2. Global association: low tracklets <-> high tracklets / termination / left-overs.
  std::vector<const Detection*> leftovers;
  std::vector<int> leftover_ids;
  for (std::size_t k = 0; k < class_dets.size(); ++k)
    if (!used[k]) {
      leftovers.push_back(class_dets[k]);
      leftover_ids.push_back(det_ids[k]);
    }
  const GlobalDecisions g = global_association(low, high, leftovers, cc, R, cfg, ct ? &ct->global : nullptr);
  if (ct) {
    for (auto& l : ct->global.row_labels)
      if (l.is_detection()) l.value = leftover_ids[static_cast<std::size_t>(l.value)];  // frame index
  }
  for (const Pair& p : g.extensions) {
    const int det = leftover_ids[static_cast<std::size_t>(p.b)];
    Tracklet& t = *low[static_cast<std::size_t>(p.a)];
    apply_extension(t, dets[static_cast<std::size_t>(det)], det, p.terms, frame, time, R, cc.size_update, cc.measurement.velocity);
    decide(TraceEvent::Extend, t.id, -1, det, p.terms);
  }
  for (const Pair& p : g.merges) {
    Tracklet& lo = *low[static_cast<std::size_t>(p.a)];
    Tracklet& hi = *high[static_cast<std::size_t>(p.b)];
    if (!time_compatible(lo, hi)) continue;  // the low one was extended into hi's span
    const std::int64_t lo_id = lo.id, hi_id = hi.id;
    merge_into(hi, lo);
    decide(TraceEvent::Merge, hi.id, hi.id == lo_id ? hi_id : lo_id, hi.detection_now, p.terms);
  }
  for (int i : g.terminations) {
    Tracklet& t = *low[static_cast<std::size_t>(i)];
    if (t.associated_now) continue;  // its column went to a detection: it lives on
    t.removed = true;
    decide(TraceEvent::Terminate, t.id, -1, -1, {});
  }
  if (trace)
    for (Tracklet* t : high)
      if (!t->associated_now && !t->removed) decide(TraceEvent::Missed, t->id, -1, -1, {});

  // 3. Births from what is left.
  for (int k : g.births) {
    const int det = leftover_ids[static_cast<std::size_t>(k)];
    tracks.emplace_back(next_id++, c, dets[static_cast<std::size_t>(det)], frame, time, cc, model_for(c),
                        cfg.history_length);
    Tracklet& t = tracks.back();
    t.born_now = t.associated_now = true;
    t.detection_now = det;
    decide(TraceEvent::Birth, t.id, -1, det, {});
    // emplace_back may have moved the vector: high/low pointers are not used after this.
  }
}

FrameResult Tracker::Impl::report(std::int64_t frame, double time, const std::optional<EgoPose>& pose) const {
  FrameResult r;
  r.frame = frame;
  r.time = time;
  r.tracks.reserve(tracks.size());
  for (const Tracklet& t : tracks) {
    const ClassConfig& cc = of(t.category);
    motion::Ekf est = t.current();
    motion::Ekf next = est.predicted(predict_horizon, cc.process);
    if (pose) {  // back into this frame's ego frame
      const double c = std::cos(-pose->yaw), s = std::sin(-pose->yaw);
      const Eigen::Vector3d back(-(c * pose->x - s * pose->y), -(s * pose->x + c * pose->y), -pose->z);
      est.transform(-pose->yaw, back);
      next.transform(-pose->yaw, back);
    }
    TrackReport o;
    o.id = t.id;
    o.category = t.category;
    o.box = t.box_of(est);
    o.confidence = t.confidence;
    o.high_confidence = t.confidence > cc.tau_c;
    o.associated = t.associated_now;
    o.detection_index = t.detection_now;
    o.birth_frame = t.head_frame;
    o.num_associated = t.num_associated;
    o.num_missed = t.missed(frame);
    o.motion = est.kind();
    o.speed = est.speed();
    o.state = est.x();
    o.covariance = est.P();
    if (cfg.report_prediction) {
      o.predicted_xy = next.x().head<2>();
      o.predicted_cov_xy = next.P().topLeftCorner<2, 2>();
    }
    switch (cc.score) {
      case ReportScore::Detection: o.score = t.last_score; break;
      case ReportScore::Confidence: o.score = t.confidence; break;
      case ReportScore::Product: o.score = t.last_score * t.confidence; break;
      case ReportScore::MeanDetection: o.score = t.sum_score / std::max(t.num_associated, 1); break;
    }
    const OutputPolicy& op = cfg.output;
    o.reported = !(op.skip_newborn && t.born_now) && (!op.only_associated || t.associated_now) &&
                 (!op.only_high || o.high_confidence) && t.confidence >= cc.min_report_confidence;
    r.tracks.push_back(std::move(o));
  }
  return r;
}

}  // namespace mot3d
