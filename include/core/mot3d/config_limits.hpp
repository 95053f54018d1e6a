// Upper bounds of the integer sizes of a TrackerConfig (validate() enforces them):
// memory and time per frame stay bounded whatever a configuration file says.
#pragma once

namespace mot3d {

constexpr int kMaxSizeWindow = 1000;       ///< ClassConfig::size_window, associated sizes averaged
constexpr int kMaxConfidenceWindow = 1000; ///< ClassConfig::confidence_window, affinities averaged
constexpr int kMaxHistoryLength = 10000;   ///< TrackerConfig::history_length, states per tracklet

}  // namespace mot3d
