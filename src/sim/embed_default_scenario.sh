#!/bin/sh
# Regenerates src/sim/default_scenario.cpp from examples/scenarios/intersection.yaml.
set -e
cd "$(dirname "$0")/../.."
out=src/sim/default_scenario.cpp
{
  echo '// The scenario of `mot3d demo` / `mot3d simulate` without --scenario, compiled in so that'
  echo '// a fresh build runs it without examples/. A copy of examples/scenarios/intersection.yaml:'
  echo '// regenerate with src/sim/embed_default_scenario.sh (test DefaultScenario.MatchesExample).'
  echo '#include "mot3d/sim/scenario_yaml.hpp"'
  echo ''
  echo 'namespace mot3d::sim {'
  echo ''
  echo 'const std::string& default_scenario_text() {'
  printf '%s' '  static const std::string text = R"mot3d_yaml('
  cat examples/scenarios/intersection.yaml
  echo ')mot3d_yaml";'
  echo '  return text;'
  echo '}'
  echo ''
  echo '}  // namespace mot3d::sim'
} > "$out"
