// The association trace as a JSON-lines file (`mot3d track --trace DIR` writes
// DIR/SSSS.trace.jsonl). Line 1 is a header {"format":"mot3d-trace","version":2};
// every further line is one FrameTrace (include/mot3d/trace.hpp):
//   {"sequence":"0000","frame":12,"time":1.2,
//    "tracklets":[{"id","category","high","confidence","box":[x,y,z,l,w,h,yaw],
//                  "state":[..],"cov":[row-major]}],
//    "categories":[{"category":"Car",
//       "local": {"rows":["t3",..],"cols":["d0",..],
//                 "entries":[[row,col,position,size,cost,"local"],..],
//                 "assignment":[[row,col],..],"gated_out":N},
//       "global":{... same, blocks "merge"/"terminate"/"extend" ...}}],
//    "decisions":[{"event":"merge","category":"Car","track":3,"other":9,"det":-1,
//                  "position":-1.2,"size":-0.01}]}
// Labels (TraceLabel): "t<tracklet id>" or "d<index into the frame's detections>"; blocks
// (TraceBlock) by their names in mot3d/names.hpp. Boxes, states and covariances are in the
// tracking frame (the world frame when poses are given). Version 1 (integer labels with
// -(1 + index) for detections, one-letter blocks) is rejected with a message.
#pragma once

#include "mot3d/io/atomic_file.hpp"
#include "mot3d/trace.hpp"

#include <string>
#include <vector>

namespace mot3d::io {

/// The trace format version written and the only one read.
constexpr int kTraceVersion = 2;

struct TracedFrame {
  std::string sequence;
  FrameTrace trace;
};

std::string trace_line(const std::string& sequence, const FrameTrace& trace);

/// Streams frames into a temporary file; commit() makes it appear atomically.
class TraceWriter {
 public:
  explicit TraceWriter(const std::string& path);
  void write(const std::string& sequence, const FrameTrace& trace);
  void commit();

 private:
  AtomicFile file_;
};

/// Reads a whole trace; throws ParseError(path:line) on malformed input.
std::vector<TracedFrame> read_trace(const std::string& path);

/// "local_match", "extend", ... -> TraceEvent; throws std::invalid_argument otherwise.
TraceEvent trace_event_from_string(const std::string& s);

}  // namespace mot3d::io
