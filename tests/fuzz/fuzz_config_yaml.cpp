// libFuzzer target: tracker configuration YAML (apply_tracker_config_yaml).
#include "fuzz_input.hpp"
#include "mot3d/io/config_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mot3d::fuzz::expect_parse_error_only([&] {
    mot3d::io::apply_tracker_config_yaml(mot3d::kitti_preset(), mot3d::fuzz::text(data, size), "in.yaml");
  });
  return 0;
}
