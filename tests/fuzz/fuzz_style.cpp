// libFuzzer target: render/figure style YAML (viewer::parse_style; built when the viewer is).
#include "fuzz_input.hpp"
#include "mot3d/scene/style.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mot3d::fuzz::expect_parse_error_only([&] { mot3d::viewer::parse_style(mot3d::fuzz::text(data, size), "style.yaml"); });
  return 0;
}
