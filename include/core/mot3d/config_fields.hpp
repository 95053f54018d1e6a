// The one table of the tracker configuration's fields: YAML key, member, bounds, unit and
// meaning of each. The YAML reader and writer, `--set`, validate() and the reference page
// docs/config.md all iterate it, so a field is described once. Plain data: no YAML here.
#pragma once

#include "mot3d/config.hpp"

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace mot3d {

/// An enum member seen through its name table (names.hpp), type-erased.
struct ChoiceRef {
  void* value;
  const char* (*get)(const void* value);               ///< the value's name
  bool (*set)(void* value, std::string_view name);     ///< false: not a name of the table
  std::string (*names)();                              ///< every accepted name: "a, b, c"
};

/// The member a field reads and writes, in one configuration.
using FieldRef = std::variant<double*, int*, bool*, std::array<double, 4>*, ChoiceRef>;

enum class FieldScope {
  Global,      ///< a key of the top level ("max_dt", "output.box")
  PerClass,    ///< a key under classes.<Car|Pedestrian|Cyclist|all>
  EveryClass,  ///< a top-level key that sets a per-class member of every class (output.score)
};

/// Allowed values of a number (of each item of a list of numbers); an infinite end is none.
struct FieldBounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  bool contains(double v) const;  ///< finite and within the bounds
  std::string text() const;       ///< "in [0, 1e6]", "in (0, 1)", "< 0", "> 0"
};

struct ConfigField {
  std::string_view key;   ///< dotted; below the top level, or below classes.<class> (PerClass)
  FieldScope scope;
  FieldBounds bounds;     ///< numbers only
  std::string_view unit;  ///< "m", "s", "m/s", "rad", ...; empty: none
  std::string_view meaning;
  /// The member in `config`; `class_index` (index into TrackerConfig::classes) is ignored
  /// for Global fields.
  FieldRef (*at)(TrackerConfig& config, std::size_t class_index);
};

/// Every field, in the order configurations are written: global ones, then per-class ones.
const std::vector<ConfigField>& config_fields();

/// The dotted key of `field` for class `class_index` ("classes.Car.beta", "max_dt").
std::string field_key(const ConfigField& field, std::size_t class_index);

}  // namespace mot3d
