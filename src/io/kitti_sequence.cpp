#include "mot3d/io/kitti_sequence.hpp"

#include <set>
#include <stdexcept>

namespace mot3d::io {

SequenceOutput track_sequence(
    Tracker& tracker, const SequenceInput& in,
    const std::function<void(const FrameResult&, const std::vector<Detection>&)>& on_frame,
    const std::function<void(const FrameTrace&)>& on_trace) {
  FrameTrace trace;
  tracker.reset();
  SequenceOutput out;
  std::set<std::int64_t> ids;
  std::size_t next = 0;
  std::vector<Detection> dets;
  std::vector<const KittiDetection*> raw;
  const ImageBoxSource image_box = tracker.config().output.image_box;
  for (int frame = 0; frame < in.num_frames; ++frame) {
    dets.clear();
    raw.clear();
    while (next < in.detections.size() && in.detections[next].frame == frame) {
      dets.push_back(in.detections[next].detection);
      raw.push_back(&in.detections[next]);
      ++next;
    }
    double time = frame / in.frame_rate;
    std::optional<EgoPose> pose;
    if (!in.poses.empty()) {
      auto it = in.poses.find(frame);
      if (it == in.poses.end())
        throw std::runtime_error("sequence " + in.name + ": no ego pose for frame " + std::to_string(frame));
      time = it->second.time;
      pose = it->second.pose;
    }
    const FrameResult r = tracker.step(frame, time, dets, pose, on_trace ? &trace : nullptr);
    if (on_frame) on_frame(r, dets);
    if (on_trace) on_trace(trace);
    for (const TrackReport& t : r.tracks) {
      if (!t.reported) continue;
      KittiObject o;
      o.frame = frame;
      o.track_id = static_cast<int>(t.id);
      o.type = to_string(t.category);
      o.box = ground_to_camera(t.box);
      o.alpha = observation_angle(o.box);
      if (image_box == ImageBoxSource::Projection) {
        if (in.calib)
          if (auto b = seed_code_image_box(o.box, *in.calib)) o.image_box = *b;
      } else if (t.detection_index >= 0 && raw[static_cast<std::size_t>(t.detection_index)]->detection.image_box) {
        o.image_box = *raw[static_cast<std::size_t>(t.detection_index)]->detection.image_box;
      } else if (in.calib) {
        if (auto b = project_to_image(o.box, *in.calib)) o.image_box = *b;
      }
      o.score = t.score;
      ids.insert(t.id);
      out.results.push_back(std::move(o));
    }
    ++out.frames;
  }
  if (next < in.detections.size())
    throw std::runtime_error("sequence " + in.name + ": detections beyond the last frame (" +
                             std::to_string(in.detections[next].frame) + ")");
  out.tracks = static_cast<int>(ids.size());
  return out;
}

}  // namespace mot3d::io
