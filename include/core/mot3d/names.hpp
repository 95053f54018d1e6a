// One name table per enum: the spelling used in files, on the command line and in
// messages. Display names (labels drawn on images, table headings) are derived from it
// with display_name(), never spelled again.
#pragma once

#include "mot3d/config.hpp"
#include "mot3d/trace.hpp"
#include "mot3d/types.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mot3d {

template <class E>
using NameTable = std::vector<std::pair<std::string, E>>;

/// The table's name of `value` ("?" if the table lacks it).
template <class E>
const char* name_in(const NameTable<E>& table, E value) {
  for (const auto& [name, v] : table)
    if (v == value) return name.c_str();
  return "?";
}

/// Exact match; with `dashes_as_underscores`, "id-switch" also reads as "id_switch".
template <class E>
std::optional<E> parse_name(const NameTable<E>& table, std::string_view s, bool dashes_as_underscores = false) {
  std::string key(s);
  if (dashes_as_underscores)
    for (char& c : key)
      if (c == '-') c = '_';
  for (const auto& [name, v] : table)
    if (name == key) return v;
  return std::nullopt;
}

/// "a, b, c": the accepted names, for error messages.
template <class E>
std::string joined_names(const NameTable<E>& table) {
  std::string out;
  for (const auto& entry : table) out += (out.empty() ? "" : ", ") + entry.first;
  return out;
}

/// "id_switch" -> "id switch".
std::string display_name(std::string_view name);

/// Car, Pedestrian, Cyclist (Unknown is never a valid input).
const NameTable<Category>& category_names();
/// ctrv, cv, seed_ctrv, seed_cv
const NameTable<MotionModelKind>& motion_model_names();
/// greedy, hungarian
const NameTable<LapSolverKind>& solver_names();
/// seed, paper
const NameTable<TerminationCost>& termination_names();
/// detection, confidence, product, mean_detection
const NameTable<ReportScore>& score_names();
/// product, sum
const NameTable<SizeAffinityForm>& size_form_names();
/// window_mean, recursive
const NameTable<SizeUpdate>& size_update_names();
/// filter, mean_velocity
const NameTable<TrackletAffinity>& tracklet_affinity_names();
/// mahalanobis, giou
const NameTable<PositionAffinity>& position_affinity_names();
/// detection, projection
const NameTable<ImageBoxSource>& image_box_names();
/// filter, detection
const NameTable<ReportedBox>& reported_box_names();
/// local_match, extend, merge, terminate, birth, missed
const NameTable<TraceEvent>& trace_event_names();
/// local, merge, terminate, extend (the trace's cost-matrix blocks)
const NameTable<TraceBlock>& trace_block_names();

}  // namespace mot3d
