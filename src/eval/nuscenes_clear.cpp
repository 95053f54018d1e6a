#include "nuscenes_clear.hpp"

#include "mot3d/lap.hpp"

#include <algorithm>
#include <cmath>

namespace mot3d::eval::nuscenes::detail {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Events of one GT object over the counted frames of its scene.
struct ObjectHistory {
  std::vector<std::pair<long, bool>> events;  // (frame, not a MISS)
};

}  // namespace

double sklearn_distance(double ax, double ay, double bx, double by) {
  const double xx = ax * ax + ay * ay;
  const double yy = bx * bx + by * by;
  const double dot = ax * bx + ay * by;
  double d = -2 * dot;
  d += xx;
  d += yy;
  return std::sqrt(std::max(d, 0.0));
}

ClassScenes class_frames(const Tracks& tracks, int cls, double dist_th_tp) {
  ClassScenes out(tracks.scenes.size());
  for (std::size_t s = 0; s < tracks.scenes.size(); ++s) {
    const SceneTracks& st = tracks.scenes[s];
    out[s].resize(st.gt.size());
    for (std::size_t f = 0; f < st.gt.size(); ++f) {
      ClassFrame& cf = out[s][f];
      std::vector<const EvalBox*> g, p;
      for (const EvalBox& b : st.gt[f])
        if (b.cls == cls) g.push_back(&b);
      for (const EvalBox& b : st.pred[f])
        if (b.cls == cls) p.push_back(&b);
      for (const EvalBox* b : g) cf.gt_ids.push_back(b->id);
      for (const EvalBox* b : p) {
        cf.pred_ids.push_back(b->id);
        cf.pred_scores.push_back(b->score);
      }
      cf.dist.assign(g.size() * p.size(), kNaN);
      for (std::size_t i = 0; i < g.size(); ++i)
        for (std::size_t j = 0; j < p.size(); ++j) {
          const double d = sklearn_distance(g[i]->x, g[i]->y, p[j]->x, p[j]->y);
          if (!(d >= dist_th_tp)) cf.dist[i * p.size() + j] = d;
        }
    }
  }
  return out;
}

PassMetrics accumulate(const ClassScenes& scenes, double threshold, std::vector<double>* match_scores) {
  long frames = 0, matches = 0, switches = 0, misses = 0, fps = 0;
  double dist_sum = 0;
  std::vector<ObjectHistory> objects;  // every (scene, GT id) seen
  std::vector<int> cols, rows, sub_rows, sub_cols, col_of_row;
  std::vector<char> gt_masked, pred_masked;
  std::vector<double> cost;
  for (const auto& scene : scenes) {
    int num_ids = 0;
    for (const ClassFrame& cf : scene)
      for (int id : cf.gt_ids) num_ids = std::max(num_ids, id + 1);
    const std::size_t base = objects.size();
    objects.resize(base + static_cast<std::size_t>(num_ids));
    std::vector<int> last_hid(static_cast<std::size_t>(num_ids), -1);  // motmetrics' self.m
    for (const ClassFrame& cf : scene) {
      cols.clear();
      for (std::size_t j = 0; j < cf.pred_ids.size(); ++j)
        if (std::isnan(threshold) || cf.pred_scores[j] >= threshold) cols.push_back(static_cast<int>(j));
      const std::size_t ng = cf.gt_ids.size(), np = cols.size(), stride = cf.pred_ids.size();
      if (ng == 0 && np == 0) continue;
      const long frame = frames++;
      gt_masked.assign(ng, 0);
      pred_masked.assign(np, 0);
      auto d = [&](std::size_t i, std::size_t jj) { return cf.dist[i * stride + static_cast<std::size_t>(cols[jj])]; };
      std::vector<int> matched_hids;  // ids with a MATCH this frame
      auto record = [&](std::size_t i, std::size_t jj, bool is_switch) {
        gt_masked[i] = 1;
        pred_masked[jj] = 1;
        const int o = cf.gt_ids[i], h = cf.pred_ids[static_cast<std::size_t>(cols[jj])];
        last_hid[static_cast<std::size_t>(o)] = h;
        dist_sum += d(i, jj);
        if (is_switch) ++switches;
        else {
          ++matches;
          matched_hids.push_back(h);
        }
        objects[base + static_cast<std::size_t>(o)].events.emplace_back(frame, true);
      };
      if (ng > 0 && np > 0) {
        // 1. Carry over: the first free column with the last matched hypothesis id.
        for (std::size_t i = 0; i < ng; ++i) {
          const int h = last_hid[static_cast<std::size_t>(cf.gt_ids[i])];
          if (h < 0) continue;
          for (std::size_t jj = 0; jj < np; ++jj) {
            if (pred_masked[jj] || cf.pred_ids[static_cast<std::size_t>(cols[jj])] != h) continue;
            if (!std::isnan(d(i, jj))) record(i, jj, false);
            break;
          }
        }
        // 2. Minimum-cost assignment of the rest (motmetrics' expensive-edge completion).
        sub_rows.clear();
        sub_cols.clear();
        double c = 0;
        std::vector<char> col_used(np, 0);
        for (std::size_t i = 0; i < ng; ++i) {
          if (gt_masked[i]) continue;
          bool any = false;
          for (std::size_t jj = 0; jj < np; ++jj)
            if (!pred_masked[jj] && !std::isnan(d(i, jj))) {
              any = true;
              col_used[jj] = 1;
              c = std::max(c, std::abs(d(i, jj)));
            }
          if (any) sub_rows.push_back(static_cast<int>(i));
        }
        for (std::size_t jj = 0; jj < np; ++jj)
          if (col_used[jj]) sub_cols.push_back(static_cast<int>(jj));
        if (!sub_rows.empty()) {
          c += 1;
          const double big = 2.0 * static_cast<double>(std::min(ng, np)) * c + 1;
          const int nr = static_cast<int>(sub_rows.size()), nc = static_cast<int>(sub_cols.size());
          cost.assign(static_cast<std::size_t>(nr * nc), big);
          for (int r = 0; r < nr; ++r)
            for (int k = 0; k < nc; ++k) {
              const double v = d(static_cast<std::size_t>(sub_rows[static_cast<std::size_t>(r)]),
                                 static_cast<std::size_t>(sub_cols[static_cast<std::size_t>(k)]));
              if (!std::isnan(v)) cost[static_cast<std::size_t>(r * nc + k)] = v;
            }
          lap::SparseCost m;  // dense: every cell is an entry (expensive edges cost `big`)
          m.clear(nr, nc);
          for (int r = 0; r < nr; ++r)
            for (int k = 0; k < nc; ++k) m.add(r, k, cost[static_cast<std::size_t>(r * nc + k)]);
          col_of_row = lap::solve_hungarian(m).row_to_col;
          for (int r = 0; r < nr; ++r) {
            const int k = col_of_row[static_cast<std::size_t>(r)];
            if (k < 0) continue;
            const std::size_t i = static_cast<std::size_t>(sub_rows[static_cast<std::size_t>(r)]);
            const std::size_t jj = static_cast<std::size_t>(sub_cols[static_cast<std::size_t>(k)]);
            if (std::isnan(d(i, jj))) continue;
            const int o = cf.gt_ids[i], h = cf.pred_ids[static_cast<std::size_t>(cols[jj])];
            const int prev = last_hid[static_cast<std::size_t>(o)];
            record(i, jj, prev >= 0 && prev != h);
          }
        }
      }
      // 3./4. Misses and false positives.
      for (std::size_t i = 0; i < ng; ++i)
        if (!gt_masked[i]) {
          ++misses;
          objects[base + static_cast<std::size_t>(cf.gt_ids[i])].events.emplace_back(frame, false);
        }
      for (std::size_t jj = 0; jj < np; ++jj)
        if (!pred_masked[jj]) ++fps;
      if (match_scores)
        for (std::size_t jj = 0; jj < np; ++jj) {
          const int h = cf.pred_ids[static_cast<std::size_t>(cols[jj])];
          if (std::find(matched_hids.begin(), matched_hids.end(), h) != matched_hids.end())
            match_scores->push_back(cf.pred_scores[static_cast<std::size_t>(cols[jj])]);
        }
    }
  }

  PassMetrics m;
  const double objects_total = static_cast<double>(matches + switches + misses);
  m.gt = objects_total;
  m.tp = static_cast<double>(matches);
  m.fp = static_cast<double>(fps);
  m.fn = static_cast<double>(misses);
  m.ids = static_cast<double>(switches);
  const double detections = static_cast<double>(matches + switches);
  m.recall = objects_total > 0 ? detections / objects_total : kNaN;
  {  // devkit motar / mota_custom / motp_custom / faf
    const double recall = m.tp / m.gt;
    const double nominator = (m.fn + m.ids + m.fp) - (1 - recall) * m.gt;
    const double denominator = recall * m.gt;
    m.motar = denominator == 0 ? kNaN : std::max(0.0, 1 - 1.0 * nominator / denominator);
    m.mota = std::max(0.0, 1. - (m.fn + m.ids + m.fp) / m.gt);
    m.motp = detections == 0 ? kNaN : dist_sum / detections;
    m.faf = m.fp / static_cast<double>(frames) * 100;
  }
  double tid = 0, lgd = 0;
  long tracked_objects = 0;
  for (const ObjectHistory& o : objects) {
    if (o.events.empty()) continue;
    long tracked = 0;
    for (const auto& e : o.events) tracked += e.second;
    const double ratio = static_cast<double>(tracked) / static_cast<double>(o.events.size());
    if (ratio >= 0.8) ++m.mt;
    if (ratio < 0.2) ++m.ml;
    if (tracked == 0) continue;
    ++tracked_objects;
    // Fragmentations: tracked -> MISS changes between the first and last tracked event.
    std::size_t first = 0, last = o.events.size() - 1;
    while (!o.events[first].second) ++first;
    while (!o.events[last].second) --last;
    for (std::size_t i = first + 1; i <= last; ++i)
      if (!o.events[i].second && o.events[i - 1].second) ++m.frag;
    tid += static_cast<double>(o.events[first].first - o.events.front().first) * 0.5;
    // Longest run of frames without a tracked event between the object's first and last frame.
    long gap = 0, cur = 0;
    std::size_t e = 0;
    for (long f = o.events.front().first; f <= o.events.back().first; ++f) {
      while (e < o.events.size() && o.events[e].first < f) ++e;
      const bool matched = e < o.events.size() && o.events[e].first == f && o.events[e].second;
      if (matched) {
        gap = std::max(gap, cur);
        cur = 0;
      } else {
        ++cur;
      }
    }
    gap = std::max(gap, cur);
    lgd += static_cast<double>(gap) * 0.5;
  }
  m.tid = tracked_objects == 0 ? kNaN : tid / static_cast<double>(tracked_objects);
  m.lgd = tracked_objects == 0 ? kNaN : lgd / static_cast<double>(tracked_objects);
  return m;
}

}  // namespace mot3d::eval::nuscenes::detail
