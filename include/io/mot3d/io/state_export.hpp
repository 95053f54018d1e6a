// Per-frame export of what the tracker knew, for the renderer and for later analysis:
// a JSON-lines file (`mot3d track --export-states FILE`). Line 1 is a header
// {"format":"mot3d-states","version":2,...}; every further line is one frame:
//   {"sequence":"0000","frame":12,"time":1.2,
//    "detections":[{"category":"Car","score":..,"box":[x,y,z,l,w,h,yaw]}, ...],
//    "tracks":[{"id":..,"category":..,"box":[x,y,z,l,w,h,yaw],"confidence":..,
//               "high":true,"associated":true,"reported":true,"score":..,"det":3,
//               "birth":..,"L":..,"W":..,"speed":..,"motion":"ctrv"|"cv",
//               "state":[..],"cov":[row-major] (layout: mot3d/types.hpp StateField),
//               "pred_xy":[x,y],"pred_cov":[xx,xy,yx,yy]}, ...]}
// Boxes, states and covariances are in the frame the detections were given in (the ego
// frame when poses are given: TrackReport's frame, not the tracking frame); a ground-plane
// frame, x, y on the ground, z up; metres, radians.
#pragma once

#include "mot3d/io/atomic_file.hpp"
#include "mot3d/types.hpp"

#include <memory>
#include <string>
#include <vector>

namespace mot3d::io {

/// The version written and the only one read (1 had no "motion").
constexpr int kStateExportVersion = 2;

struct ExportedFrame {
  std::string sequence;
  FrameResult result;
  std::vector<Detection> detections;
};

/// Streams frames into a temporary file; commit() makes it appear atomically.
class StateExportWriter {
 public:
  explicit StateExportWriter(const std::string& path);
  void write(const std::string& sequence, const FrameResult& result,
             const std::vector<Detection>& detections);
  void commit();

 private:
  AtomicFile file_;
};

/// One frame as a JSON line (no newline).
std::string state_export_line(const std::string& sequence, const FrameResult& result,
                              const std::vector<Detection>& detections);
/// Reads a whole export; throws ParseError(path:line) on malformed lines.
std::vector<ExportedFrame> read_state_export(const std::string& path);

}  // namespace mot3d::io
