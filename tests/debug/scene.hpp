// Small scripted scenes for the failure finder: objects on known paths, detections
// made from them, the real Tracker run through pipeline::track_sequence, and the ground
// truth, results and trace written as the KITTI folders `mot3d inspect` reads.
#pragma once

#include "mot3d/debug/failures.hpp"
#include "mot3d/io/kitti.hpp"
#include "mot3d/pipeline/track_sequence.hpp"
#include "mot3d/io/trace_io.hpp"
#include "shared_data.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace mot3d::test {

struct SceneObject {
  int gt_id = 0;
  Category category = Category::Car;
  Box3D box;             ///< ground-plane frame
  bool detected = true;  ///< a detection is made this frame
  bool labelled = true;  ///< a GT line is written this frame
  int occluded = 0;      ///< KITTI occlusion level of the GT line (3: ignored)
};

struct Scene {
  std::string name = "0000";
  /// objects[frame]
  std::vector<std::vector<SceneObject>> frames;
  TrackerConfig config = scene_config();

  /// Every box scored with the detector's score (all equal here), so that the
  /// evaluator's best-MOTA score threshold never removes a whole track from a scene.
  static TrackerConfig scene_config() {
    TrackerConfig c = ground_preset();
    for (auto& cc : c.classes) cc.score = ReportScore::Detection;
    return c;
  }
};

struct SceneRun {
  std::string dir, trace, gt, results;
  std::vector<FrameTrace> traces;
  std::vector<FrameResult> frames;
  std::vector<io::KittiObject> results_written;
};

inline io::KittiObject scene_label(int frame, int id, const SceneObject& o) {
  io::KittiObject k;
  k.frame = frame;
  k.track_id = id;
  k.type = to_string(o.category);
  k.occluded = o.occluded;
  k.box = io::ground_to_camera(o.box);
  k.image_box = {100, 100, 200, 220};  // tall enough (> 25 px) to count as an FP when unmatched
  return k;
}

/// Runs the tracker on the scene and writes DIR/{label_02,results,trace}.
inline SceneRun run_scene(const Scene& scene, const std::string& tag) {
  SceneRun r;
  r.dir = temp_dir("debug_" + tag);
  r.gt = r.dir + "/label_02";
  r.results = r.dir + "/results";
  r.trace = r.dir + "/trace";
  for (const auto& d : {r.gt, r.results, r.trace}) std::filesystem::create_directories(d);
  pipeline::SequenceInput in;
  in.name = scene.name;
  in.num_frames = static_cast<int>(scene.frames.size());
  std::vector<io::KittiObject> gt;
  for (int f = 0; f < in.num_frames; ++f)
    for (const SceneObject& o : scene.frames[static_cast<std::size_t>(f)]) {
      if (o.detected) {
        io::KittiDetection d;
        d.frame = f;
        d.detection.box = o.box;
        d.detection.category = o.category;
        d.detection.score = 5.0;
        d.detection.image_box = Box2D{100, 100, 200, 220};
        in.detections.push_back(d);
      }
      if (o.labelled) gt.push_back(scene_label(f, o.gt_id, o));
    }
  Tracker tracker(scene.config);
  io::TraceWriter writer(r.trace + "/" + scene.name + ".trace.jsonl");
  const auto out = pipeline::track_sequence(
      tracker, in, [&](const FrameResult& fr, const std::vector<Detection>&) { r.frames.push_back(fr); },
      [&](const FrameTrace& t) {
        r.traces.push_back(t);
        writer.write(scene.name, t);
      });
  writer.commit();
  r.results_written = out.results;
  io::write_kitti_tracking(r.results + "/" + scene.name + ".txt", out.results);
  io::write_kitti_tracking(r.gt + "/" + scene.name + ".txt", gt);
  return r;
}

inline debug::FailureReport inspect_scene(const SceneRun& r, Category c, double iou = 0.25) {
  debug::InspectRequest q;
  q.trace = r.trace;
  q.gt_dir = r.gt;
  q.results_dir = r.results;
  q.category = c;
  q.iou = iou;
  return debug::find_failures(q);
}

/// A box of the class's usual size, heading yaw, at (x, y).
inline Box3D box_at(Category c, double x, double y, double yaw = 0) {
  if (c == Category::Pedestrian) return {x, y, 0.9, 0.8, 0.6, 1.75, yaw};
  return {x, y, 0.8, 4.2, 1.8, 1.6, yaw};
}

}  // namespace mot3d::test
