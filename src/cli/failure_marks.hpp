// The evaluator's failures as the plain marks the renderer draws (the viewer does not
// link the debug library).
#pragma once

#include "mot3d/debug/failures.hpp"
#include "mot3d/scene/events.hpp"

#include <vector>

namespace mot3d::cli {

inline std::vector<viewer::FailureMark> failure_marks(const debug::FailureReport& report) {
  std::vector<viewer::FailureMark> out;
  out.reserve(report.events.size());
  for (const auto& e : report.events) out.push_back({e.sequence, e.frame, e.kind, e.track_ids, e.gt_id});
  return out;
}

}  // namespace mot3d::cli
