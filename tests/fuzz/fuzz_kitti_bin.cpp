// libFuzzer target: KITTI velodyne .bin point clouds (read_kitti_bin).
#include "fuzz_input.hpp"
#include "mot3d/pointcloud/pointcloud.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mot3d::fuzz::as_file(data, size, ".bin");
  mot3d::fuzz::expect_parse_error_only([&] { mot3d::pointcloud::read_kitti_bin(path); });
  return 0;
}
