// libFuzzer target: KITTI calibration files (read_kitti_calib).
#include "fuzz_input.hpp"
#include "mot3d/io/kitti.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mot3d::fuzz::as_file(data, size, ".txt");
  mot3d::fuzz::expect_parse_error_only([&] { mot3d::io::read_kitti_calib(path); });
  return 0;
}
