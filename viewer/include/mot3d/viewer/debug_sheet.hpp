// One debugging sheet for one frame (`mot3d inspect ... --frame N --output DIR`):
// bird's-eye views around the event (before / at / after), the local and global cost
// matrices as heatmaps with the chosen assignment marked and rows/columns labelled by
// tracklet ID and detection index, and a text panel with affinity terms and confidences.
#pragma once

#include "mot3d/scene/events.hpp"

#include <string>
#include <vector>

namespace mot3d::viewer {

struct DebugSheetRequest {
  std::string trace;         ///< SSSS.trace.jsonl
  std::string states;        ///< SSSS.jsonl state export (optional, "" if none)
  std::string gt_dir;        ///< KITTI label_02 folder (optional)
  std::string sequence;      ///< e.g. "0000"
  int frame = 0;
  int context = 1;           ///< frames before / after shown beside the event frame
  std::vector<FailureMark> failures;  ///< events to mark (optional)
  std::string output_dir;    ///< writes <output_dir>/sheet_<sequence>_<frame 6 digits>.png
  int width = 1920, height = 1080;
};

/// Returns the path written. Throws std::runtime_error (e.g. no GL context).
std::string render_debug_sheet(const DebugSheetRequest& request);

}  // namespace mot3d::viewer
