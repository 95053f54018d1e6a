#include "mot3d/eval/detection_score.hpp"

#include "mot3d/angles.hpp"
#include "mot3d/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace mot3d::eval {

namespace {

// Band of a horizontal range, or -1 beyond the last edge (or before the first).
int band_of(double range_m, const std::vector<double>& edges) {
  for (std::size_t k = 0; k + 1 < edges.size(); ++k)
    if (range_m >= edges[k] && range_m < edges[k + 1]) return static_cast<int>(k);
  return -1;
}

double ground_distance(const Box3D& a, const Box3D& b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::size_t idx(Category c) { return static_cast<std::size_t>(c); }

}  // namespace

BoxErrorSums& BoxErrorSums::operator+=(const BoxErrorSums& o) {
  count += o.count, centre_m += o.centre_m, length_m += o.length_m, width_m += o.width_m, height_m += o.height_m;
  heading_rad += o.heading_rad;
  return *this;
}

GroundScore& GroundScore::operator+=(const GroundScore& o) {
  object_points += o.object_points, object_points_kept += o.object_points_kept;
  ground_points += o.ground_points, ground_points_left += o.ground_points_left;
  return *this;
}

ClusterScore& ClusterScore::operator+=(const ClusterScore& o) {
  objects += o.objects, unclustered += o.unclustered, split += o.split, merged += o.merged;
  return *this;
}

PrCounts DetectionScore::total(Category c, const std::vector<double>& edges, double max_range_m) const {
  PrCounts t;
  const auto& bands = by_range[idx(c)];
  for (std::size_t k = 0; k < bands.size() && k + 1 < edges.size(); ++k)
    if (edges[k + 1] <= max_range_m + 1e-9) t += bands[k];
  return t;
}

DetectionScore& DetectionScore::operator+=(const DetectionScore& o) {
  for (std::size_t c = 0; c < by_range.size(); ++c) {
    if (by_range[c].size() != o.by_range[c].size()) throw std::invalid_argument("detection scores with different range bands");
    for (std::size_t k = 0; k < by_range[c].size(); ++k) by_range[c][k] += o.by_range[c][k];
    for (std::size_t k = 0; k < 3; ++k) by_occlusion[c][k] += o.by_occlusion[c][k];
    box[c] += o.box[c];
  }
  for (std::size_t r = 0; r < confusion.size(); ++r)
    for (std::size_t k = 0; k < confusion[r].size(); ++k) confusion[r][k] += o.confusion[r][k];
  frames += o.frames;
  return *this;
}

DetectionScore empty_score(const DetScoreConfig& cfg) {
  DetectionScore s;
  const std::size_t bands = cfg.range_edges_m.size() > 1 ? cfg.range_edges_m.size() - 1 : 0;
  for (auto& b : s.by_range) b.assign(bands, PrCounts{});
  return s;
}

DetectionMatch match_detections(const std::vector<DetTruth>& truth, const std::vector<Detection>& detections,
                                const DetScoreConfig& cfg) {
  const auto& edges = cfg.range_edges_m;
  DetectionMatch m;
  m.truth_band.resize(truth.size());
  m.detection_band.resize(detections.size());
  m.counted.resize(truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    m.truth_band[i] = band_of(std::hypot(truth[i].box.x, truth[i].box.y), edges);
    m.counted[i] = truth[i].category != Category::Unknown && truth[i].occlusion <= cfg.max_occlusion && m.truth_band[i] >= 0;
  }
  for (std::size_t j = 0; j < detections.size(); ++j)
    m.detection_band[j] = band_of(std::hypot(detections[j].box.x, detections[j].box.y), edges);

  // Same-class matching, closest pairs first (ties: lower truth, then lower detection index).
  struct Pair {
    double d;
    std::size_t i, j;
  };
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!m.counted[i]) continue;
    for (std::size_t j = 0; j < detections.size(); ++j) {
      if (detections[j].category != truth[i].category || m.detection_band[j] < 0) continue;
      const double d = ground_distance(truth[i].box, detections[j].box);
      if (d < cfg.gate(truth[i].category)) pairs.push_back({d, i, j});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.d != b.d ? a.d < b.d : a.i != b.i ? a.i < b.i : a.j < b.j;
  });
  m.truth_match.assign(truth.size(), -1);
  m.detection_match.assign(detections.size(), -1);
  for (const Pair& p : pairs) {
    if (m.truth_match[p.i] >= 0 || m.detection_match[p.j] >= 0) continue;
    m.truth_match[p.i] = static_cast<int>(p.j);
    m.detection_match[p.j] = static_cast<int>(p.i);
  }
  // An unmatched detection on an object not counted is ignored, unless it also lies on a
  // counted object of another class.
  m.false_positive.assign(detections.size(), false);
  m.other_class.assign(detections.size(), -1);
  for (std::size_t j = 0; j < detections.size(); ++j) {
    const Detection& det = detections[j];
    if (m.detection_match[j] >= 0 || det.category == Category::Unknown || m.detection_band[j] < 0) continue;
    bool ignored = false;
    int other = -1;
    double best = 0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (truth[i].category == Category::Unknown) continue;
      const double d = ground_distance(truth[i].box, det.box);
      if (d >= cfg.gate(truth[i].category)) continue;
      if (!m.counted[i]) {
        if (truth[i].category == det.category) ignored = true;
        continue;
      }
      if (truth[i].category != det.category && (other < 0 || d < best)) other = static_cast<int>(i), best = d;
    }
    m.false_positive[j] = !(ignored && other < 0);
    m.other_class[j] = other;
  }
  return m;
}

void score_frame(const std::vector<DetTruth>& truth, const std::vector<Detection>& detections,
                 const DetScoreConfig& cfg, DetectionScore& score) {
  ++score.frames;
  const DetectionMatch m = match_detections(truth, detections, cfg);
  const std::vector<int>& tband = m.truth_band;
  const std::vector<int>& dband = m.detection_band;
  const std::vector<bool>& counted = m.counted;
  const std::vector<int>& truth_match = m.truth_match;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth_match[i] < 0) continue;
    const std::size_t j = static_cast<std::size_t>(truth_match[i]);
    const Box3D& t = truth[i].box;
    const Box3D& d = detections[j].box;
    const std::size_t c = idx(truth[i].category);
    score.by_range[c][static_cast<std::size_t>(tband[i])].tp += 1;
    score.by_occlusion[c][static_cast<std::size_t>(std::clamp(truth[i].occlusion, 0, 2))].tp += 1;
    score.confusion[c][c] += 1;
    BoxErrorSums& e = score.box[c];
    e.count += 1;
    e.centre_m += ground_distance(t, d);
    e.length_m += std::abs(d.l - t.l);
    e.width_m += std::abs(d.w - t.w);
    e.height_m += std::abs(d.h - t.h);
    const double dyaw = std::abs(wrap_angle(d.yaw - t.yaw));
    e.heading_rad += std::min(dyaw, kPi - dyaw);
  }

  // Unmatched detections: on an object of another class, on clutter, or on nothing.
  std::vector<bool> seen_as_other(truth.size(), false);
  for (std::size_t j = 0; j < detections.size(); ++j) {
    if (!m.false_positive[j]) continue;
    const Detection& det = detections[j];
    const int other = m.other_class[j];
    const std::size_t c = idx(det.category);
    score.by_range[c][static_cast<std::size_t>(dband[j])].fp += 1;
    if (other >= 0) {
      score.confusion[idx(truth[static_cast<std::size_t>(other)].category)][c] += 1;
      seen_as_other[static_cast<std::size_t>(other)] = true;
      continue;
    }
    bool on_clutter = false;
    for (const DetTruth& t : truth)
      if (t.category == Category::Unknown && FootprintTest(t.box, cfg.clutter_margin_m).contains(det.box.x, det.box.y)) on_clutter = true;
    score.confusion[on_clutter ? kConfusionClutter : kConfusionBackground][c] += 1;
  }
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!counted[i] || truth_match[i] >= 0) continue;
    const std::size_t c = idx(truth[i].category);
    score.by_range[c][static_cast<std::size_t>(tband[i])].fn += 1;
    score.by_occlusion[c][static_cast<std::size_t>(std::clamp(truth[i].occlusion, 0, 2))].fn += 1;
    if (!seen_as_other[i]) score.confusion[c][kConfusionMissed] += 1;
  }
}

std::vector<int> label_points(const std::vector<float>& x, const std::vector<float>& y, const std::vector<float>& z,
                              const std::vector<DetTruth>& truth, double ground_z_m, double margin_m, double ground_band_m) {
  if (x.size() != y.size() || x.size() != z.size()) throw std::invalid_argument("label_points: coordinate arrays differ in length");
  struct Prepared {
    double x, y, c, s, hl, hw, z0, z1, radius;
  };
  std::vector<Prepared> boxes;
  boxes.reserve(truth.size());
  for (const DetTruth& t : truth) {
    const Box3D& b = t.box;
    const double hl = 0.5 * b.l + margin_m, hw = 0.5 * b.w + margin_m;
    boxes.push_back({b.x, b.y, std::cos(b.yaw), std::sin(b.yaw), hl, hw, b.z - 0.5 * b.h - margin_m,
                     b.z + 0.5 * b.h + margin_m, std::hypot(hl, hw)});
  }
  std::vector<int> labels(x.size(), kNoObject);
  for (std::size_t p = 0; p < x.size(); ++p) {
    const double px = x[p], py = y[p], pz = z[p];
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const Prepared& b = boxes[i];
      const double dx = px - b.x, dy = py - b.y;
      if (std::abs(dx) > b.radius || std::abs(dy) > b.radius || pz < b.z0 || pz > b.z1) continue;
      if (std::abs(b.c * dx + b.s * dy) <= b.hl && std::abs(-b.s * dx + b.c * dy) <= b.hw) {
        labels[p] = static_cast<int>(i);
        break;
      }
    }
    if (labels[p] == kNoObject && std::abs(pz - ground_z_m) <= ground_band_m) labels[p] = kGroundPoint;
  }
  return labels;
}

GroundScore score_ground(const std::vector<int>& labels, const std::vector<std::uint8_t>& is_ground) {
  if (labels.size() != is_ground.size()) throw std::invalid_argument("score_ground: labels and ground mask differ in length");
  GroundScore g;
  for (std::size_t p = 0; p < labels.size(); ++p) {
    if (labels[p] >= 0) g.object_points += 1, g.object_points_kept += !is_ground[p];
    if (labels[p] == kGroundPoint) g.ground_points += 1, g.ground_points_left += !is_ground[p];
  }
  return g;
}

ClusterScore score_clusters(const std::vector<int>& labels, const std::vector<std::vector<int>>& clusters,
                            const std::vector<DetTruth>& truth, const DetScoreConfig& cfg, int min_points) {
  ClusterScore out;
  std::vector<long> total(truth.size(), 0);
  for (int l : labels)
    if (l >= 0 && static_cast<std::size_t>(l) < truth.size()) total[static_cast<std::size_t>(l)] += 1;
  // Per cluster: points of each truth object.
  std::vector<std::map<int, long>> counts(clusters.size());
  std::vector<std::vector<std::pair<std::size_t, long>>> of_object(truth.size());  // (cluster, points)
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    for (int p : clusters[k]) {
      const int l = labels.at(static_cast<std::size_t>(p));
      if (l >= 0 && static_cast<std::size_t>(l) < truth.size()) counts[k][l] += 1;
    }
    for (const auto& [l, n] : counts[k]) of_object[static_cast<std::size_t>(l)].push_back({k, n});
  }
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const DetTruth& t = truth[i];
    if (t.category == Category::Unknown || t.occlusion > cfg.max_occlusion) continue;
    if (band_of(std::hypot(t.box.x, t.box.y), cfg.range_edges_m) < 0 || total[i] < min_points) continue;
    out.objects += 1;
    long clustered = 0, best = 0;
    std::size_t main = 0;
    for (const auto& [k, n] : of_object[i]) {
      clustered += n;
      if (n > best) best = n, main = k;
    }
    if (best < min_points) {
      out.unclustered += 1;
      continue;
    }
    int big = 0;
    for (const auto& [k, n] : of_object[i]) big += n >= std::max<double>(min_points, 0.1 * static_cast<double>(clustered));
    if (big >= 2) out.split += 1;
    const double floor_other = std::max<double>(min_points, 0.1 * static_cast<double>(clusters[main].size()));
    for (const auto& [l, n] : counts[main])
      if (static_cast<std::size_t>(l) != i && static_cast<double>(n) >= floor_other) {
        out.merged += 1;
        break;
      }
  }
  return out;
}

LossCounts& LossCounts::operator+=(const LossCounts& o) {
  for (std::size_t c = 0; c < missed.size(); ++c) {
    for (std::size_t k = 0; k < missed[c].size(); ++k) missed[c][k] += o.missed[c][k];
    for (std::size_t k = 0; k < false_positives[c].size(); ++k) false_positives[c][k] += o.false_positives[c][k];
  }
  return *this;
}

LossCounts attribute_losses(const std::vector<DetTruth>& truth, const std::vector<int>& labels,
                            const std::vector<std::vector<int>>& clusters, const std::vector<Detection>& per_cluster,
                            const DetScoreConfig& cfg, std::vector<int>* dropped_cluster, int min_points) {
  if (per_cluster.size() != clusters.size()) throw std::invalid_argument("attribute_losses: one detection per cluster needed");
  // The output, and the cluster of each detection.
  std::vector<Detection> dets;
  std::vector<std::size_t> cluster_of;
  std::vector<int> det_of(clusters.size(), -1);
  for (std::size_t k = 0; k < per_cluster.size(); ++k)
    if (per_cluster[k].category != Category::Unknown) {
      det_of[k] = static_cast<int>(dets.size());
      dets.push_back(per_cluster[k]);
      cluster_of.push_back(k);
    }
  const DetectionMatch m = match_detections(truth, dets, cfg);

  // Points per (cluster, label); labels below 0 are kNoObject and kGroundPoint.
  std::vector<std::map<int, long>> counts(clusters.size());
  std::vector<long> clustered(truth.size(), 0);
  for (std::size_t k = 0; k < clusters.size(); ++k)
    for (int p : clusters[k]) {
      const int l = labels.at(static_cast<std::size_t>(p));
      counts[k][l] += 1;
      if (l >= 0 && static_cast<std::size_t>(l) < truth.size()) clustered[static_cast<std::size_t>(l)] += 1;
    }
  std::vector<long> total(truth.size(), 0);
  for (int l : labels)
    if (l >= 0 && static_cast<std::size_t>(l) < truth.size()) total[static_cast<std::size_t>(l)] += 1;
  std::vector<int> main(truth.size(), -1);
  std::vector<long> main_points(truth.size(), 0);
  for (std::size_t k = 0; k < clusters.size(); ++k)
    for (const auto& [l, n] : counts[k])
      if (l >= 0 && static_cast<std::size_t>(l) < truth.size() && n > main_points[static_cast<std::size_t>(l)])
        main_points[static_cast<std::size_t>(l)] = n, main[static_cast<std::size_t>(l)] = static_cast<int>(k);

  LossCounts out;
  if (dropped_cluster) dropped_cluster->assign(truth.size(), -1);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!m.counted[i] || m.truth_match[i] >= 0) continue;
    MissCause why = MissCause::Taken;
    const int k = main[i];
    if (total[i] < min_points || k < 0) why = MissCause::FewPoints;
    else if (2 * main_points[i] < clustered[i]) why = MissCause::Split;
    else if (4 * (static_cast<long>(clusters[static_cast<std::size_t>(k)].size()) - main_points[i]) >=
             static_cast<long>(clusters[static_cast<std::size_t>(k)].size()))
      why = MissCause::Merged;
    else if (det_of[static_cast<std::size_t>(k)] < 0) {
      why = MissCause::Dropped;
      if (dropped_cluster) (*dropped_cluster)[i] = k;
    }    else {
      const Detection& d = dets[static_cast<std::size_t>(det_of[static_cast<std::size_t>(k)])];
      if (d.category != truth[i].category) why = MissCause::WrongClass;
      else if (ground_distance(d.box, truth[i].box) >= cfg.gate(truth[i].category)) why = MissCause::Misplaced;
    }
    out.missed[idx(truth[i].category)][static_cast<std::size_t>(why)] += 1;
  }
  for (std::size_t j = 0; j < dets.size(); ++j) {
    if (!m.false_positive[j]) continue;
    const auto& c = counts[cluster_of[j]];
    const auto top = std::max_element(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    FalseCause why = FalseCause::Nothing;
    if (top != c.end() && top->first == kGroundPoint) why = FalseCause::Ground;
    else if (top != c.end() && top->first >= 0 && static_cast<std::size_t>(top->first) < truth.size()) {
      const Category t = truth[static_cast<std::size_t>(top->first)].category;
      why = t == Category::Unknown ? FalseCause::Clutter : t == dets[j].category ? FalseCause::SameClass : FalseCause::OtherClass;
    }
    out.false_positives[idx(dets[j].category)][static_cast<std::size_t>(why)] += 1;
  }
  return out;
}

}  // namespace mot3d::eval
