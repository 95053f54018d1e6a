// Finds tracklet/detection pairs that can pass the gate, without testing all n*m
// pairs: detections sorted by x, each tracklet scans only its gate radius.
#pragma once

#include "affinity.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mot3d {

/// Calls fn(track_index, detection_index) for every pair inside the planar pre-gate
/// (candidate_radius: cfg's gate and position term).
template <class Fn>
void for_each_candidate(const std::vector<Tracklet*>& tracks, const std::vector<const Detection*>& dets,
                        const motion::MeasMat& R, const ClassConfig& cfg, Fn&& fn) {
  if (tracks.empty() || dets.empty()) return;
  std::vector<int> order(dets.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return dets[static_cast<std::size_t>(a)]->box.x < dets[static_cast<std::size_t>(b)]->box.x;
  });
  std::vector<double> xs(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) xs[i] = dets[static_cast<std::size_t>(order[i])]->box.x;
  const BoxExtent largest = largest_extent(dets);
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    const motion::Ekf& p = tracks[t]->predicted;
    const double radius = candidate_radius(*tracks[t], R, cfg, largest);  // metres, may be infinite
    const double x = p.x()(0), y = p.x()(1);
    auto it = std::lower_bound(xs.begin(), xs.end(), x - radius);
    for (; it != xs.end() && *it <= x + radius; ++it) {
      const int d = order[static_cast<std::size_t>(it - xs.begin())];
      const Detection& det = *dets[static_cast<std::size_t>(d)];
      const double dx = det.box.x - x, dy = det.box.y - y;
      if (dx * dx + dy * dy <= radius * radius) fn(static_cast<int>(t), d);
    }
  }
}

}  // namespace mot3d
