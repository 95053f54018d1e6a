// libFuzzer target: the evaluator's JSON report as `mot3d plot` reads it (read_eval_json).
#include "fuzz_input.hpp"
#include "mot3d/io/eval_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mot3d::fuzz::as_file(data, size, ".eval.json");
  mot3d::fuzz::expect_parse_error_only([&] { mot3d::io::read_eval_json(path); });
  return 0;
}
