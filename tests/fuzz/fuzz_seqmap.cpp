// libFuzzer target: KITTI seqmap files (eval::read_seqmap).
#include "fuzz_input.hpp"
#include "mot3d/eval.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mot3d::fuzz::as_file(data, size, ".seqmap");
  mot3d::fuzz::expect_parse_error_only([&] { mot3d::eval::read_seqmap(path); });
  return 0;
}
