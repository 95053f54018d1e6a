// The error of a configuration check: std::invalid_argument that also names the field it
// concerns, as a dotted path in the keys of the YAML files ("classes.Car.beta",
// "detector.crop.max_range_m"), so that a file reader can point at the line that set it.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace mot3d {

class FieldError : public std::invalid_argument {
 public:
  FieldError(std::string field, const std::string& message) : std::invalid_argument(message), field_(std::move(field)) {}
  /// Dotted YAML key path of the offending field (the first one, when a rule relates two).
  const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

}  // namespace mot3d
