// The association trace as a JSON-lines file (`mot3d track --trace DIR` writes
// DIR/SSSS.trace.jsonl). Line 1 is a header {"format":"mot3d-trace","version":1};
// every further line is one FrameTrace (include/mot3d/trace.hpp):
//   {"sequence":"0000","frame":12,"time":1.2,
//    "tracklets":[{"id","category","high","confidence","box":[x,y,z,l,w,h,yaw],
//                  "state":[..],"cov":[row-major]}],
//    "categories":[{"category":"Car",
//       "local": {"rows":[labels],"cols":[labels],"entries":[[row,col,position,size,cost,"L"],..],
//                 "assignment":[[row,col],..],"gated_out":N},
//       "global":{... same, blocks "A"/"B"/"C" ...}}],
//    "decisions":[{"event":"merge","category":"Car","track":3,"other":9,"det":-1,
//                  "position":-1.2,"size":-0.01}]}
// Labels: tracklet IDs, or -(1 + detection index). Tracking frame (world frame with poses).
#pragma once

#include "mot3d/io/atomic_file.hpp"
#include "mot3d/trace.hpp"

#include <string>
#include <vector>

namespace mot3d::io {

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
