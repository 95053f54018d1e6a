#include "trajectories.hpp"

namespace mot3d::eval::detail {

void TrajectoryBuilder::add_frame(int frame_slot, const Frame& f, const std::vector<int>& pair_of_g) {
  const int G = static_cast<int>(f.gt.size());
  for (int g = 0; g < G; ++g) traj_[static_cast<std::size_t>(f.gt[g].trajectory)].push_back({frame_slot, g, -1, false});
  // The reference writes match and ignore flags to the trajectory's last entry, which
  // matters only if a GT id appears twice in a frame.
  for (int g = 0; g < G; ++g) {
    auto& a = traj_[static_cast<std::size_t>(f.gt[g].trajectory)].back();
    if (pair_of_g[g] >= 0) a.matched_id = f.trk[f.pairs[pair_of_g[g]].t].track_id;
    if (f.gt[g].ignored) a.ignored = true;
  }
}

TrajectoryStats TrajectoryBuilder::finish(std::vector<FrameMatches>* frames) const {
  TrajectoryStats st;
  auto mark = [&](const Appearance& a, bool ids) {
    if (!frames) return;
    auto& gm = (*frames)[static_cast<std::size_t>(a.frame)].gt[static_cast<std::size_t>(a.g)];
    (ids ? gm.id_switch : gm.fragmentation) = true;
  };
  for (const auto& g : traj_) {
    ++st.trajectories;
    if (g.empty()) continue;
    bool all_ignored = true, all_missed = true;
    long n_ignored = 0;
    for (const auto& a : g) {
      all_ignored = all_ignored && a.ignored;
      all_missed = all_missed && a.matched_id == -1;
      n_ignored += a.ignored ? 1 : 0;
    }
    if (all_ignored) {
      ++st.ignored_trajectories;
      continue;
    }
    if (all_missed) {
      ++st.ml;
      continue;
    }
    const std::size_t n = g.size();
    int last_id = g[0].matched_id;
    long tracked = g[0].matched_id != -1 ? 1 : 0;  // the first appearance counts even if ignored
    for (std::size_t k = 1; k < n; ++k) {
      if (g[k].ignored) {
        last_id = -1;
        continue;
      }
      const int m = g[k].matched_id, prev = g[k - 1].matched_id;
      if (last_id != m && last_id != -1 && m != -1 && prev != -1) {
        ++st.ids;
        mark(g[k], true);
      }
      if (k < n - 1 && prev != m && last_id != -1 && m != -1 && g[k + 1].matched_id != -1) {
        ++st.frag;
        mark(g[k], false);
      }
      if (m != -1) {
        ++tracked;
        last_id = m;
      }
    }
    if (n > 1 && g[n - 2].matched_id != g[n - 1].matched_id && last_id != -1 &&
        g[n - 1].matched_id != -1 && !g[n - 1].ignored) {
      ++st.frag;
      mark(g[n - 1], false);
    }
    const double ratio = static_cast<double>(tracked) / static_cast<double>(static_cast<long>(n) - n_ignored);
    if (ratio > 0.8)
      ++st.mt;
    else if (ratio < 0.2)
      ++st.ml;
    else
      ++st.pt;
  }
  return st;
}

}  // namespace mot3d::eval::detail
