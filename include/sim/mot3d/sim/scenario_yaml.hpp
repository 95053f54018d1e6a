// Loading scenarios from YAML (examples/scenarios/*.yaml). Keys carry their units
// (x_m, yaw_deg, speed_mps, ...); unknown keys are errors so that typos do not pass
// silently. Every error is a mot3d::io::ParseError "file:line: message".
#pragma once

#include "mot3d/sim/scenario.hpp"

#include <string>

namespace mot3d::sim {

Scenario load_scenario(const std::string& path);
/// Same, from text in memory; `name` is used in error messages.
Scenario parse_scenario(const std::string& text, const std::string& name);

/// The default scenario compiled into the binary (identical to
/// examples/scenarios/intersection.yaml; a test keeps them in sync).
const std::string& default_scenario_text();
/// Name used in error messages and the manifest for the embedded scenario.
inline const char* kDefaultScenarioName = "<embedded>/intersection.yaml";
Scenario default_scenario();

}  // namespace mot3d::sim
