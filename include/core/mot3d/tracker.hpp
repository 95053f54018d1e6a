// The two-stage tracker of Dao & Fremont (2021). Small public surface; the
// machinery lives in src/core.
#pragma once

#include "mot3d/config.hpp"
#include "mot3d/types.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace mot3d {

struct FrameTrace;  // see mot3d/trace.hpp (optional per-frame association record)

class Tracker {
 public:
  explicit Tracker(TrackerConfig config = kitti_preset());
  ~Tracker();
  Tracker(Tracker&&) noexcept;
  Tracker& operator=(Tracker&&) noexcept;

  /// Advances the tracker to `time` (seconds, strictly increasing) with this frame's
  /// detections. With `ego_pose`, detections are in the ego frame and tracking runs in
  /// the world frame; reported boxes are expressed back in the ego frame.
  /// Throws std::invalid_argument on non-increasing time or non-finite/negative boxes.
  FrameResult step(std::int64_t frame, double time, const std::vector<Detection>& detections,
                   const std::optional<EgoPose>& ego_pose = std::nullopt);

  /// Same, also filling `trace` with what the association stages saw and decided.
  FrameResult step(std::int64_t frame, double time, const std::vector<Detection>& detections,
                   const std::optional<EgoPose>& ego_pose, FrameTrace* trace);

  const TrackerConfig& config() const;
  /// Number of live tracklets.
  std::size_t size() const;
  /// Forget everything (new sequence); track IDs start again at 1, so a sequence's
  /// output does not depend on which sequences the same tracker ran before.
  void reset();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mot3d
