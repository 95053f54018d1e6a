// libFuzzer target: AB3DMOT/PointRCNN detection files (parse_kitti_detections).
#include "fuzz_input.hpp"
#include "mot3d/io/kitti.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mot3d::fuzz::expect_parse_error_only([&] { mot3d::io::parse_kitti_detections(mot3d::fuzz::text(data, size), "in.txt"); });
  return 0;
}
