// libFuzzer target: PCD point clouds (read_pcd: our header check, then PCL).
#include "fuzz_input.hpp"
#include "mot3d/pointcloud/pointcloud.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mot3d::fuzz::as_file(data, size, ".pcd");
  mot3d::fuzz::expect_parse_error_only([&] { mot3d::pointcloud::read_pcd(path); });
  return 0;
}
