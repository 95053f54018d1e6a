// libFuzzer target: KITTI tracking label and result files (parse_kitti_tracking), and the writer on what was read.
#include "fuzz_input.hpp"
#include "mot3d/io/kitti.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mot3d::fuzz::expect_parse_error_only([&] {
    for (const auto& o : mot3d::io::parse_kitti_tracking(mot3d::fuzz::text(data, size), "in.txt"))
      (void)mot3d::io::format_kitti_object(o);
  });
  return 0;
}
