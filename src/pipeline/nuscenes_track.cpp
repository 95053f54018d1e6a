#include "mot3d/pipeline/nuscenes_track.hpp"

#include "mot3d/io/nuscenes_frames.hpp"
#include "mot3d/pipeline/track_sequence.hpp"
#include "mot3d/tracker.hpp"
#include "mot3d/strings.hpp"

#include <cmath>
#include <stdexcept>

namespace mot3d::pipeline {

namespace ns = io::nuscenes;

Category parameter_class(const std::string& c) {
  if (c == "car" || c == "truck" || c == "bus" || c == "trailer") return Category::Car;
  if (c == "pedestrian") return Category::Pedestrian;
  if (c == "bicycle" || c == "motorcycle") return Category::Cyclist;
  throw std::invalid_argument(quoted_value(c) + " is not a nuScenes tracking class");
}

TrackerConfig nuscenes_tracking_config(TrackerConfig base) {
  base.output.skip_newborn = false;
  for (auto& c : base.classes) c.score = ReportScore::Detection;
  return base;
}

std::map<std::string, double> default_score_floors() {
  std::map<std::string, double> f;
  for (const auto& c : ns::tracking_classes()) f[c] = 0.1;
  return f;
}

ns::Submission track_nuscenes(const ns::Database& db, const ns::Submission& dets, const std::vector<int>& scenes,
                              const NuScenesTrackOptions& opt, NuScenesTrackStats* stats, const NuScenesFrameSink& sink) {
  if (dets.kind != ns::SubmissionKind::Detection) throw std::invalid_argument("track_nuscenes needs a detection submission");
  validate(opt.config);
  const TrackerConfig config = resolved_for_frame_rate(opt.config, kKeyframeRateHz);
  if (!config.report_prediction) throw std::invalid_argument("velocities need report_prediction");
  NuScenesTrackStats st;
  ns::Submission out;
  out.kind = ns::SubmissionKind::Tracking;
  out.meta = dets.meta;
  const auto& classes = ns::tracking_classes();
  for (int si : scenes) {
    const ns::Scene& scene = db.scenes[static_cast<std::size_t>(si)];
    ++st.scenes;
    std::vector<std::vector<ns::SubmissionBox>> per_sample(scene.samples.size());
    std::vector<const std::vector<ns::SubmissionBox>*> inputs;
    for (int smp : scene.samples) {
      const ns::Sample& s = db.samples[static_cast<std::size_t>(smp)];
      const auto* boxes = dets.find(s.token);
      if (!boxes) throw std::invalid_argument("the detections have no entry for sample " + s.token.str() + " of scene " + scene.name);
      inputs.push_back(boxes);
      st.detections += static_cast<long>(boxes->size());
    }
    const std::int64_t t0 = db.samples[static_cast<std::size_t>(scene.samples.front())].timestamp_us;
    for (const std::string& cls : classes) {
      const Category core = parameter_class(cls);
      const auto floor_it = opt.score_floor.find(cls);
      const double floor = floor_it == opt.score_floor.end() ? 0.0 : floor_it->second;
      Tracker tracker(config);
      std::vector<Detection> frame;
      for (std::size_t f = 0; f < scene.samples.size(); ++f) {
        const ns::Sample& s = db.samples[static_cast<std::size_t>(scene.samples[f])];
        frame.clear();
        for (const ns::SubmissionBox& b : *inputs[f]) {
          if (b.name != cls || !(b.score >= floor)) continue;
          Detection d;
          d.box = ns::to_box3d(b.translation, b.size, b.rotation);
          d.category = core;
          d.score = b.score;
          if (std::isfinite(b.velocity[0]) && std::isfinite(b.velocity[1]))  // the devkit allows NaN
            d.velocity = Eigen::Vector2d(b.velocity[0], b.velocity[1]);
          frame.push_back(d);
        }
        st.detections_tracked += static_cast<long>(frame.size());
        // The detections are already in the global frame: an identity ego pose makes the
        // tracker run in that frame (and not add its sensor-frame process noise).
        const double time = static_cast<double>(s.timestamp_us - t0) * 1e-6;  // seconds
        const FrameResult r = tracker.step(static_cast<std::int64_t>(f), time, frame, EgoPose{});
        if (sink) sink(scene.name, cls, r, frame);
        for (const TrackReport& t : r.tracks) {
          if (!t.reported) continue;
          ns::SubmissionBox b;
          const Detection* det = t.detection_index >= 0 ? &frame[static_cast<std::size_t>(t.detection_index)] : nullptr;
          ns::from_box3d(written_box(t, det, config.output.box), b.translation, b.size, b.rotation);
          b.velocity = {(t.predicted_xy.x() - t.box.x) / config.predict_dt,
                        (t.predicted_xy.y() - t.box.y) / config.predict_dt};
          b.name = cls;
          b.score = t.score;
          b.tracking_id = scene.name + "_" + cls + "_" + std::to_string(t.id);
          per_sample[f].push_back(std::move(b));
        }
      }
    }
    for (std::size_t f = 0; f < scene.samples.size(); ++f) {
      auto& boxes = per_sample[f];
      if (boxes.size() > 500) {  // the devkit's limit: keep the best-scored
        std::stable_sort(boxes.begin(), boxes.end(), [](const ns::SubmissionBox& a, const ns::SubmissionBox& b) { return a.score > b.score; });
        boxes.resize(500);
      }
      st.boxes_written += static_cast<long>(boxes.size());
      ++st.samples;
      out.add_sample(db.samples[static_cast<std::size_t>(scene.samples[f])].token, std::move(boxes));
    }
  }
  if (stats) *stats = st;
  return out;
}

}  // namespace mot3d::pipeline
