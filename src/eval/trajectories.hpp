// IDS, FRAG and MT/PT/ML per GT trajectory, with the reference's exact rules.
#pragma once

#include "prepared.hpp"

#include <vector>

namespace mot3d::eval::detail {

struct TrajectoryStats {
  long ids = 0, frag = 0, mt = 0, pt = 0, ml = 0;
  long trajectories = 0, ignored_trajectories = 0;
};

class TrajectoryBuilder {
 public:
  explicit TrajectoryBuilder(std::size_t num_trajectories) : traj_(num_trajectories) {}
  /// Appends this frame's appearances; pair_of_g holds the chosen pair per GT box.
  void add_frame(int frame_slot, const Frame& f, const std::vector<int>& pair_of_g);
  /// Counts over all trajectories; with `frames` (one entry per frame slot, in order),
  /// marks the GT appearances where an IDS or FRAG is counted.
  TrajectoryStats finish(std::vector<FrameMatches>* frames) const;

 private:
  struct Appearance {
    int frame = 0, g = 0;
    int matched_id = -1;  ///< result track id, -1 if missed
    bool ignored = false;
  };
  std::vector<std::vector<Appearance>> traj_;
};

}  // namespace mot3d::eval::detail
