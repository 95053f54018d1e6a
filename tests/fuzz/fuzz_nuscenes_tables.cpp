// libFuzzer target: the nuScenes tables (nuscenes::load_database). The input is the twelve
// tables the loader reads, separated by lines "@@" (log last); missing ones are empty.
#include "fuzz_input.hpp"
#include "mot3d/io/nuscenes_db.hpp"

#include <filesystem>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* tables[] = {"category", "attribute", "visibility", "sensor", "calibrated_sensor", "scene",
                                 "sample", "sample_data", "ego_pose", "instance", "sample_annotation", "log"};
  static const std::string root = mot3d::fuzz::as_file(nullptr, 0, ".nuscenes");
  static const std::string dir = [] {
    std::filesystem::remove(root);
    std::filesystem::create_directories(root + "/v1.0-fuzz");
    return root + "/v1.0-fuzz";
  }();
  const std::string in = mot3d::fuzz::text(data, size);
  std::size_t from = 0;
  for (const char* t : tables) {
    std::size_t to = from > in.size() ? std::string::npos : in.find("\n@@\n", from);
    const std::string part = from > in.size() ? "" : in.substr(from, to == std::string::npos ? std::string::npos : to - from);
    mot3d::fuzz::write_file(dir + "/" + t + ".json", part);
    from = to == std::string::npos ? in.size() + 1 : to + 4;
  }
  mot3d::fuzz::expect_parse_error_only([&] { mot3d::io::nuscenes::load_database(root, "v1.0-fuzz"); });
  return 0;
}
