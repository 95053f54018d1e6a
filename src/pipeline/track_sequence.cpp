#include "mot3d/pipeline/track_sequence.hpp"

#include "mot3d/angles.hpp"
#include "mot3d/io/errors.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <utility>

namespace mot3d::pipeline {

void validate_sequence_input(const SequenceInput& in) {
  for (std::size_t i = 0; i < in.detections.size(); ++i) {
    const int f = in.detections[i].frame;
    if (f < 0 || f >= in.num_frames || (i > 0 && f < in.detections[i - 1].frame))
      throw std::invalid_argument("sequence " + in.name + ": detection frames must be sorted and in 0.." +
                                  std::to_string(in.num_frames - 1) + " (got " + std::to_string(f) + ")");
  }
  if (in.poses.empty() || in.num_frames == 0) return;
  // Keys are unique and sorted, so full coverage of 0..N-1 means: N keys, first 0, last N-1.
  const std::string src = in.poses_source.empty() ? "sequence " + in.name + " poses" : in.poses_source;
  const int first = in.poses.begin()->first, last = in.poses.rbegin()->first;
  if (first != 0 || last < in.num_frames - 1 || static_cast<long>(in.poses.size()) != last + 1L) {
    int missing = 0;
    while (missing < in.num_frames && in.poses.count(missing)) ++missing;
    throw io::ParseError(src, 0, "no ego pose for frame " + std::to_string(missing) + " (poses must cover frames 0.." +
                                 std::to_string(in.num_frames - 1) + ")");
  }
}

namespace {

// The filter's box weighted by the tracklet's confidence, the detection's by the rest; the
// detection's heading is taken modulo pi (a box and its reverse are the same box), nearest the
// filter's.
Box3D blended_box(const Box3D& filter, const Box3D& det, double confidence) {
  const double w = std::clamp(confidence, 0.0, 1.0), v = 1 - w;
  Box3D b;
  b.x = w * filter.x + v * det.x;
  b.y = w * filter.y + v * det.y;
  b.z = w * filter.z + v * det.z;
  b.l = w * filter.l + v * det.l;
  b.w = w * filter.w + v * det.w;
  b.h = w * filter.h + v * det.h;
  double d = wrap_angle(det.yaw - filter.yaw);
  if (d > kPi / 2) d -= kPi;
  else if (d < -kPi / 2) d += kPi;
  b.yaw = wrap_angle(filter.yaw + v * d);
  return b;
}

}  // namespace

Box3D written_box(const TrackReport& t, const Detection* det, ReportedBox which) {
  if (!det || which == ReportedBox::Filter) return t.box;
  if (which == ReportedBox::Detection) return det->box;
  return blended_box(t.box, det->box, t.confidence);
}

void append_kitti_results(int frame, const FrameResult& r, const std::vector<Detection>& dets,
                          const OutputPolicy& policy, const io::KittiCalib* calib,
                          std::vector<io::KittiObject>& out) {
  for (const TrackReport& t : r.tracks) {
    if (!t.reported) continue;
    const Detection* det = t.detection_index >= 0 ? &dets.at(static_cast<std::size_t>(t.detection_index)) : nullptr;
    io::KittiObject o;
    o.frame = frame;
    o.track_id = static_cast<int>(t.id);
    o.type = to_string(t.category);
    o.box = io::ground_to_camera(written_box(t, det, policy.box));
    o.alpha = io::observation_angle(o.box);
    if (policy.image_box == ImageBoxSource::Projection) {
      if (calib)
        if (auto b = io::seed_code_image_box(o.box, *calib)) o.image_box = *b;
    } else if (det && det->image_box) {
      o.image_box = *det->image_box;
    } else if (calib) {
      if (auto b = io::project_to_image(o.box, *calib)) o.image_box = *b;
    }
    o.score = t.score;
    out.push_back(std::move(o));
  }
}

SequenceInput read_sequence_input(const io::DetectionSource& source, const std::string& name,
                                  const std::string& calib_file, const std::string& poses_file, double frame_rate) {
  if (!(frame_rate > 0)) throw std::invalid_argument("frame rate must be > 0 Hz");
  SequenceInput in;
  in.name = name;
  in.frame_rate = frame_rate;
  in.detections = source.read(name);
  in.num_frames = in.detections.empty() ? 0 : in.detections.back().frame + 1;
  if (!calib_file.empty()) in.calib = io::read_kitti_calib(calib_file);
  if (!poses_file.empty()) {
    in.poses_source = poses_file;
    in.poses = io::read_poses(poses_file);
    if (!in.poses.empty()) in.num_frames = std::max(in.num_frames, in.poses.rbegin()->first + 1);
  }
  validate_sequence_input(in);
  return in;
}

SequenceStepper::SequenceStepper(Tracker& tracker, std::optional<io::KittiCalib> calib)
    : tracker_(tracker), calib_(std::move(calib)) {
  tracker_.reset();
}

const FrameResult* SequenceStepper::step(int frame, double time, const std::vector<io::KittiDetection>& detections,
                                         const std::optional<EgoPose>& pose, FrameTrace* trace) {
  if (!trace && tracker_.size() == 0 && detections.empty()) {
    // Nothing alive and nothing seen: stepping changes nothing. A trace keeps every frame
    // (the debugging tools read it frame by frame).
    ++out_.frames;
    return nullptr;
  }
  dets_.clear();
  for (const auto& d : detections) dets_.push_back(d.detection);
  result_ = tracker_.step(frame, time, dets_, pose, trace);
  for (const TrackReport& t : result_.tracks)
    if (t.reported) ids_.insert(t.id);
  append_kitti_results(frame, result_, dets_, tracker_.config().output, calib_ ? &*calib_ : nullptr, out_.results);
  ++out_.frames;
  out_.tracks = static_cast<int>(ids_.size());
  return &result_;
}

SequenceOutput track_sequence(
    Tracker& tracker, const SequenceInput& in,
    const std::function<void(const FrameResult&, const std::vector<Detection>&)>& on_frame,
    const std::function<void(const FrameTrace&)>& on_trace) {
  FrameTrace trace;
  SequenceStepper stepper(tracker, in.calib);
  std::size_t next = 0;
  std::vector<io::KittiDetection> frame_dets;
  for (int frame = 0; frame < in.num_frames; ++frame) {
    frame_dets.clear();
    while (next < in.detections.size() && in.detections[next].frame == frame) frame_dets.push_back(in.detections[next++]);
    if (!on_trace && tracker.size() == 0 && frame_dets.empty()) {
      stepper.step(frame, 0, frame_dets, std::nullopt, nullptr);  // skipped: no pose needed
      continue;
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
    const FrameResult* r = stepper.step(frame, time, frame_dets, pose, on_trace ? &trace : nullptr);
    if (on_frame) on_frame(*r, stepper.detections());
    if (on_trace) on_trace(trace);
  }
  if (next < in.detections.size())
    throw std::runtime_error("sequence " + in.name + ": detections beyond the last frame (" +
                             std::to_string(in.detections[next].frame) + ")");
  return stepper.take_output();
}

}  // namespace mot3d::pipeline
