// libFuzzer target: simulator scenario YAML (sim::parse_scenario).
#include "fuzz_input.hpp"
#include "mot3d/sim/scenario_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mot3d::fuzz::expect_parse_error_only([&] { mot3d::sim::parse_scenario(mot3d::fuzz::text(data, size), "in.yaml"); });
  return 0;
}
