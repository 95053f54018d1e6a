// The kinds of tracking failure the evaluator finds (debug::find_failures) and the renderer
// marks: one enum and one spelling for both, so that failures reach the viewer as plain data.
#pragma once

#include "mot3d/names.hpp"

namespace mot3d {

enum class FailureKind { IdSwitch, Fragmentation, FalsePositive, Miss };

/// id_switch, fragmentation, false_positive, miss: the one spelling (reports, JSON,
/// --failure-kinds, labels via display_name).
inline const NameTable<FailureKind>& failure_kind_names() {
  static const NameTable<FailureKind> t{{"id_switch", FailureKind::IdSwitch},
                                        {"fragmentation", FailureKind::Fragmentation},
                                        {"false_positive", FailureKind::FalsePositive},
                                        {"miss", FailureKind::Miss}};
  return t;
}

}  // namespace mot3d
