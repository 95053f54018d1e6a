// libFuzzer target: tracker state export, JSON lines (read_state_export).
#include "fuzz_input.hpp"
#include "mot3d/io/state_export.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mot3d::fuzz::as_file(data, size, ".jsonl");
  mot3d::fuzz::expect_parse_error_only([&] { mot3d::io::read_state_export(path); });
  return 0;
}
