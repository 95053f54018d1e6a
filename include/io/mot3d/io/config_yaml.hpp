// TrackerConfig from YAML (examples/config/*.yaml) and from `--set key=value`
// overrides. Unknown keys and bad values are errors naming the file and line. The keys
// are those of the field table (mot3d/config_fields.hpp): see docs/config.md, which
// tracker_config_reference() generates.
#pragma once

#include "mot3d/config.hpp"

#include <string>
#include <vector>

namespace mot3d::io {

/// Loads a config file; its `preset` (default kitti) is the base.
TrackerConfig load_tracker_config(const std::string& path);
/// Applies YAML text on top of `base` (`name` is used in error messages).
TrackerConfig apply_tracker_config_yaml(const TrackerConfig& base, const std::string& yaml_text,
                                        const std::string& name);
/// Applies one `dotted.key=value` override, e.g. `classes.Car.beta=5.0` or `solver=hungarian`.
void apply_override(TrackerConfig& cfg, const std::string& assignment);
/// The whole configuration as YAML (round-trips through apply_tracker_config_yaml).
std::string tracker_config_to_yaml(const TrackerConfig& cfg);
/// The reference page of every key, Markdown: docs/config.md (`mot3d track --config-reference`).
std::string tracker_config_reference();

}  // namespace mot3d::io
