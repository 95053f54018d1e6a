#include "nuscenes_tracks.hpp"

#include "nuscenes_numpy.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace mot3d::eval::nuscenes::detail {

namespace ns = io::nuscenes;

namespace {

int class_index(const std::string& name) {
  const auto& c = ns::tracking_classes();
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i] == name) return static_cast<int>(i);
  return -1;
}

// pyquaternion's rotation matrix of the normalised quaternion.
void rotation_matrix(const ns::Quat& q_in, double R[3][3]) {
  const double n = std::sqrt(q_in[0] * q_in[0] + q_in[1] * q_in[1] + q_in[2] * q_in[2] + q_in[3] * q_in[3]);
  const double w = q_in[0] / n, x = q_in[1] / n, y = q_in[2] / n, z = q_in[3] / n;
  R[0][0] = w * w + x * x - y * y - z * z;
  R[0][1] = 2 * (x * y - w * z);
  R[0][2] = 2 * (x * z + w * y);
  R[1][0] = 2 * (x * y + w * z);
  R[1][1] = w * w - x * x + y * y - z * z;
  R[1][2] = 2 * (y * z - w * x);
  R[2][0] = 2 * (x * z - w * y);
  R[2][1] = 2 * (y * z + w * x);
  R[2][2] = w * w - x * x - y * y + z * z;
}

struct Rack {
  ns::Vec3 centre, wlh;
  ns::Quat rotation;
};

struct Counter {
  std::map<std::string, StageCounts>& counts;
  void add(int cls, long StageCounts::*field) {
    ++(counts[ns::tracking_classes()[static_cast<std::size_t>(cls)]].*field);
    ++(counts["all"].*field);
  }
};

// Range, points and bicycle-rack filters of one box (filter_eval_boxes order).
bool keep_box(int cls, const ns::Vec3& t, int num_pts, const ns::LidarKeyframe& kf, const std::vector<Rack>& racks,
              const std::vector<double>& range, Counter& count) {
  count.add(cls, &StageCounts::loaded);
  const double ex = t[0] - kf.ego_translation[0], ey = t[1] - kf.ego_translation[1];
  if (!(std::sqrt(ex * ex + ey * ey) < range[static_cast<std::size_t>(cls)])) return false;
  count.add(cls, &StageCounts::after_range);
  if (num_pts == 0) return false;
  count.add(cls, &StageCounts::after_points);
  const std::string& name = ns::tracking_classes()[static_cast<std::size_t>(cls)];
  if (name == "bicycle" || name == "motorcycle")
    for (const Rack& r : racks)
      if (point_in_box(t, r.centre, r.wlh, r.rotation)) return false;
  count.add(cls, &StageCounts::after_bike_rack);
  return true;
}

}  // namespace

bool point_in_box(const ns::Vec3& p, const ns::Vec3& c, const ns::Vec3& wlh, const ns::Quat& q) {
  double R[3][3];
  rotation_matrix(q, R);
  const double w = wlh[0], l = wlh[1], h = wlh[2];
  // Corners 0, 1, 3, 4 of Box.corners(): (l/2, w/2, h/2), (l/2, -w/2, h/2), (l/2, w/2, -h/2), (-l/2, w/2, h/2).
  auto corner = [&](double sx, double sy, double sz) {
    const double lx = l / 2 * sx, ly = w / 2 * sy, lz = h / 2 * sz;
    ns::Vec3 out;
    for (int i = 0; i < 3; ++i) out[static_cast<std::size_t>(i)] = (R[i][0] * lx + R[i][1] * ly + R[i][2] * lz) + c[static_cast<std::size_t>(i)];
    return out;
  };
  const ns::Vec3 p1 = corner(1, 1, 1), py = corner(1, -1, 1), pz = corner(1, 1, -1), px = corner(-1, 1, 1);
  auto sub = [](const ns::Vec3& a, const ns::Vec3& b) { return ns::Vec3{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  auto dot = [](const ns::Vec3& a, const ns::Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const ns::Vec3 i = sub(px, p1), j = sub(py, p1), k = sub(pz, p1), v = sub(p, p1);
  const double iv = dot(i, v), jv = dot(j, v), kv = dot(k, v);
  return 0 <= iv && iv <= dot(i, i) && 0 <= jv && jv <= dot(j, j) && 0 <= kv && kv <= dot(k, k);
}

void interpolate(std::vector<std::vector<EvalBox>>& frames, const std::vector<std::int64_t>& ts) {
  struct Track {
    std::vector<int> frames;
    std::vector<EvalBox> boxes;
  };
  std::vector<Track> tracks;          // in order of first appearance
  std::unordered_map<int, int> slot;  // id -> track
  for (std::size_t f = 0; f < frames.size(); ++f)
    for (const EvalBox& b : frames[f]) {
      auto [it, fresh] = slot.emplace(b.id, static_cast<int>(tracks.size()));
      if (fresh) tracks.emplace_back();
      Track& t = tracks[static_cast<std::size_t>(it->second)];
      t.frames.push_back(static_cast<int>(f));
      t.boxes.push_back(b);
    }
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const int fi = static_cast<int>(f);
    for (const Track& t : tracks) {
      if (fi < t.frames.front() || fi > t.frames.back()) continue;
      const auto r_it = std::upper_bound(t.frames.begin(), t.frames.end(), fi);
      if (r_it != t.frames.begin() && *(r_it - 1) == fi) continue;  // the track has a box here
      const std::size_t r = static_cast<std::size_t>(r_it - t.frames.begin()), l = r - 1;
      const std::int64_t t_r = ts[static_cast<std::size_t>(t.frames[r])], t_l = ts[static_cast<std::size_t>(t.frames[l])];
      const double w = static_cast<double>(t_r - ts[f]) / static_cast<double>(t_r - t_l);
      const EvalBox& L = t.boxes[l];
      const EvalBox& R = t.boxes[r];
      EvalBox b = R;
      b.x = (1.0 - w) * L.x + w * R.x;
      b.y = (1.0 - w) * L.y + w * R.y;
      b.score = (1.0 - w) * L.score + w * R.score;
      frames[f].push_back(b);
    }
  }
}

void average_track_scores(std::vector<std::vector<EvalBox>>& frames, int num_ids) {
  std::vector<std::vector<double>> scores(static_cast<std::size_t>(num_ids));
  for (const auto& fr : frames)
    for (const EvalBox& b : fr) scores[static_cast<std::size_t>(b.id)].push_back(b.score);
  std::vector<double> mean(static_cast<std::size_t>(num_ids));
  for (std::size_t i = 0; i < scores.size(); ++i) mean[i] = np_mean(scores[i]);
  for (auto& fr : frames)
    for (EvalBox& b : fr) b.score = mean[static_cast<std::size_t>(b.id)];
}

Tracks build_tracks(const ns::Database& db, const ns::Submission& sub, const std::vector<int>& scenes,
                    const TrackingEvalConfig& cfg, bool strict_sample_set) {
  Tracks out;
  const auto& classes = ns::tracking_classes();
  std::vector<double> range;
  for (const auto& c : classes) {
    const auto it = cfg.class_range.find(c);
    if (it == cfg.class_range.end()) throw std::invalid_argument("no class range for " + c);
    range.push_back(it->second);
  }
  for (const auto& c : classes) {
    out.gt_counts[c];
    out.pred_counts[c];
  }
  out.gt_counts["all"];
  out.pred_counts["all"];
  Counter gt_count{out.gt_counts}, pred_count{out.pred_counts};

  // The submission must hold exactly the evaluated samples (devkit: equal sets).
  std::vector<char> evaluated(db.samples.size(), 0);
  for (int s : scenes)
    for (int smp : db.scenes[static_cast<std::size_t>(s)].samples) evaluated[static_cast<std::size_t>(smp)] = 1;
  const std::vector<int> known = ns::submission_sample_indices(db, sub);
  for (std::size_t k = 0; k < known.size(); ++k)
    if (strict_sample_set && !evaluated[static_cast<std::size_t>(known[k])])
      throw std::invalid_argument("submission sample " + sub.samples[k].str() + " is not in the evaluated scenes");

  // Category -> tracking class, once.
  std::vector<int> category_class(db.categories.size(), -1);
  std::vector<char> is_rack(db.categories.size(), 0);
  for (std::size_t c = 0; c < db.categories.size(); ++c) {
    category_class[c] = class_index(ns::tracking_class_of_category(db.categories[c].name));
    is_rack[c] = db.categories[c].name == "static_object.bicycle_rack";
  }

  for (int si : scenes) {
    const ns::Scene& scene = db.scenes[static_cast<std::size_t>(si)];
    SceneTracks st;
    st.name = scene.name;
    const std::size_t n = scene.samples.size();
    st.gt.resize(n);
    st.pred.resize(n);
    std::vector<std::int64_t> ts(n);
    std::unordered_map<int, int> gt_id;               // instance -> per-scene id
    std::unordered_map<std::string, int> pred_id;     // tracking_id -> per-scene id
    for (std::size_t f = 0; f < n; ++f) {
      const ns::Sample& smp = db.samples[static_cast<std::size_t>(scene.samples[f])];
      ts[f] = smp.timestamp_us;
      const ns::LidarKeyframe& kf = db.lidar_of(smp);
      std::vector<Rack> racks;
      for (int ai : smp.annotations) {
        const ns::Annotation& a = db.annotations[static_cast<std::size_t>(ai)];
        if (a.category >= 0 && is_rack[static_cast<std::size_t>(a.category)]) racks.push_back({a.translation, a.size, a.rotation});
      }
      for (int ai : smp.annotations) {
        const ns::Annotation& a = db.annotations[static_cast<std::size_t>(ai)];
        const int cls = a.category < 0 ? -1 : category_class[static_cast<std::size_t>(a.category)];
        if (cls < 0) continue;
        if (!keep_box(cls, a.translation, a.num_lidar_pts + a.num_radar_pts, kf, racks, range, gt_count)) continue;
        auto [it, fresh] = gt_id.emplace(a.instance, static_cast<int>(st.gt_instance.size()));
        if (fresh) st.gt_instance.push_back(a.instance);
        st.gt[f].push_back({a.translation[0], a.translation[1], -1.0, it->second, cls});
      }
      const auto* boxes = sub.find(smp.token);
      if (!boxes) throw std::invalid_argument("the submission has no entry for sample " + smp.token.str() + " of scene " + scene.name);
      for (const ns::SubmissionBox& b : *boxes) {
        const int cls = class_index(b.name);
        if (cls < 0) throw std::invalid_argument("sample " + smp.token.str() + ": " + quoted_value(b.name) + " is not a tracking class");
        if (!keep_box(cls, b.translation, -1, kf, racks, range, pred_count)) continue;
        auto [it, fresh] = pred_id.emplace(b.tracking_id, static_cast<int>(pred_id.size()));
        (void)fresh;
        st.pred[f].push_back({b.translation[0], b.translation[1], b.score, it->second, cls});
      }
    }
    st.num_gt_ids = static_cast<int>(st.gt_instance.size());
    st.num_pred_ids = static_cast<int>(pred_id.size());
    // Distinct (scene, id) per class after the filters.
    auto count_tracks = [&](const std::vector<std::vector<EvalBox>>& frames, int ids, std::map<std::string, StageCounts>& counts) {
      std::vector<std::vector<char>> seen(classes.size(), std::vector<char>(static_cast<std::size_t>(ids), 0));
      for (const auto& fr : frames)
        for (const EvalBox& b : fr) {
          char& s = seen[static_cast<std::size_t>(b.cls)][static_cast<std::size_t>(b.id)];
          if (!s) {  // "all" sums the classes: a track that changes class counts once per class
            ++counts[classes[static_cast<std::size_t>(b.cls)]].tracks_after_filter;
            ++counts["all"].tracks_after_filter;
          }
          s = 1;
        }
    };
    count_tracks(st.gt, st.num_gt_ids, out.gt_counts);
    count_tracks(st.pred, st.num_pred_ids, out.pred_counts);
    average_track_scores(st.pred, st.num_pred_ids);
    interpolate(st.gt, ts);
    interpolate(st.pred, ts);
    for (const auto& fr : st.gt)
      for (const EvalBox& b : fr) gt_count.add(b.cls, &StageCounts::after_interpolation);
    for (const auto& fr : st.pred)
      for (const EvalBox& b : fr) pred_count.add(b.cls, &StageCounts::after_interpolation);
    out.scenes.push_back(std::move(st));
  }
  return out;
}

}  // namespace mot3d::eval::nuscenes::detail
