// HOTA (Luiten et al., IJCV 2020) with 3D IoU as the similarity, computed like
// TrackEval's HOTA class; see docs/eval.md for the exact definition.
#pragma once

#include "prepared.hpp"

#include <vector>

namespace mot3d::eval::detail {

/// HOTA of one sequence on non-ignored GT and the results not excluded in
/// TrkBox::hota_excluded[set] (set 0: all boxes, from pass 0; 1: best-MOTA threshold).
Hota hota_sequence(const PreparedSequence& seq, int set);

/// Combines sequences: TP/FN/FP summed, AssA/AssRe/AssPr/LocA averaged weighted by TP.
Hota hota_combine(const std::vector<Hota>& sequences);

/// The 19 alpha values 0.05 + 0.05 i.
double hota_alpha(int i);

}  // namespace mot3d::eval::detail
