// The two association stages of the paper. They only decide; tracker.cpp applies.
#pragma once

#include "affinity.hpp"
#include "mot3d/lap.hpp"
#include "mot3d/config.hpp"
#include "mot3d/trace.hpp"
#include "tracklet.hpp"

#include <vector>

namespace mot3d {

struct Pair {
  int a = -1, b = -1;  ///< indices into the stage's inputs
  AffinityTerms terms;
};

/// Local stage: high-confidence tracklets (predicted to t) vs this class's detections.
/// Returns matched (tracklet, detection) pairs.
std::vector<Pair> local_association(const std::vector<Tracklet*>& high,
                                    const std::vector<const Detection*>& detections,
                                    const ClassConfig& cfg, const motion::MeasMat& R,
                                    const TrackerConfig& tc, TraceMatrix* trace);

struct GlobalDecisions {
  std::vector<Pair> merges;        ///< (low, high): low merges with high, the older ID is kept
  std::vector<int> terminations;   ///< low tracklets to terminate
  std::vector<Pair> extensions;    ///< (low, left-over detection): extend low
  std::vector<int> births;         ///< left-over detections that start tracklets
};

/// Global stage: one LAP over [[A, B], [inf, C]] (paper eq. 4-6), rows = low tracklets
/// then left-over detections, columns = high tracklets then low tracklets.
GlobalDecisions global_association(const std::vector<Tracklet*>& low, const std::vector<Tracklet*>& high,
                                   const std::vector<const Detection*>& leftovers,
                                   const ClassConfig& cfg, const motion::MeasMat& R,
                                   const TrackerConfig& tc, TraceMatrix* trace);

/// Cost of terminating a low tracklet with confidence `conf` (block B).
double termination_cost(double conf, const ClassConfig& cfg, TerminationCost kind);

}  // namespace mot3d
