// libFuzzer target: figure specs (read_figure_spec). Relative dataset paths resolve against
// the temporary folder, where nothing but the spec exists.
#include "fuzz_input.hpp"
#include "mot3d/io/figure_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mot3d::fuzz::as_file(data, size, ".figure.yaml");
  mot3d::fuzz::expect_parse_error_only([&] { mot3d::io::read_figure_spec(path); });
  return 0;
}
