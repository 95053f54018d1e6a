// libFuzzer target: association trace, JSON lines (read_trace).
#include "fuzz_input.hpp"
#include "mot3d/io/trace_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mot3d::fuzz::as_file(data, size, ".trace.jsonl");
  mot3d::fuzz::expect_parse_error_only([&] { mot3d::io::read_trace(path); });
  return 0;
}
