// A hand-written three-frame association trace for the debugging tests (sequence 0000,
// frames 0-2, matching tiny_dataset.hpp's frame numbers).
#pragma once

#include "mot3d/io/trace_io.hpp"

#include <filesystem>
#include <string>

namespace mot3d::test {

namespace fs = std::filesystem;

// A three-frame trace: track 1 (high) matched, track 2 (low) terminated at frame 1 while
// detection 1 gives birth to track 3: the termination + birth pattern of a fragment.
inline std::string write_tiny_trace(const std::string& dir) {
  fs::create_directories(dir);
  const std::string path = dir + "/0000.trace.jsonl";
  io::TraceWriter w(path);
  for (int f = 0; f < 3; ++f) {
    FrameTrace t;
    t.frame = f;
    t.time = 0.1 * f;
    TraceTracklet a;
    a.id = 1, a.category = Category::Car, a.high = true, a.confidence = 0.8;
    a.predicted_box = {10.0 + f, 2, -0.9, 4, 1.8, 1.5, 0};
    a.state = Eigen::VectorXd::Zero(7);
    a.covariance = Eigen::MatrixXd::Identity(7, 7);
    t.tracklets.push_back(a);
    TraceTracklet b = a;
    b.id = f < 2 ? 2 : 3, b.high = false, b.confidence = 0.3;
    b.predicted_box = {12.0, -3, -0.9, 4, 1.8, 1.5, 0};
    t.tracklets.push_back(b);
    CategoryTrace ct;
    ct.category = Category::Car;
    ct.local.row_labels = {TraceLabel::tracklet(1)};
    ct.local.col_labels = {TraceLabel::detection(0), TraceLabel::detection(1)};
    ct.local.entries = {{0, 0, -0.2, -0.01, 0.21, TraceBlock::Local}, {0, 1, -5, -0.1, 5.1, TraceBlock::Local}};
    ct.local.assignment = {{0, 0}};
    ct.global.row_labels = {TraceLabel::tracklet(b.id), TraceLabel::detection(1)};
    ct.global.col_labels = {TraceLabel::tracklet(1), TraceLabel::tracklet(b.id)};
    ct.global.entries = {{0, 1, 0, 0, 0.36, TraceBlock::Terminate}, {1, 1, -3, -0.2, 3.2, TraceBlock::Extend}};
    ct.global.assignment = {{0, 1}};
    t.categories.push_back(ct);
    t.decisions.push_back({TraceEvent::LocalMatch, Category::Car, 1, -1, 0, -0.2, -0.01});
    if (f == 1) {
      t.decisions.push_back({TraceEvent::Terminate, Category::Car, 2, -1, -1, 0, 0});
      t.decisions.push_back({TraceEvent::Birth, Category::Car, 3, -1, 1, 0, 0});
    }
    w.write("0000", t);
  }
  w.commit();
  return path;
}

}  // namespace mot3d::test
