// libFuzzer target: nuScenes submissions (nuscenes::read_submission); the first byte picks
// a detection (even) or a tracking (odd) submission.
#include "fuzz_input.hpp"
#include "mot3d/io/nuscenes_submission.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  using mot3d::io::nuscenes::SubmissionKind;
  const SubmissionKind kind = (data[0] & 1) ? SubmissionKind::Tracking : SubmissionKind::Detection;
  const std::string path = mot3d::fuzz::as_file(data + 1, size - 1, ".json");
  mot3d::fuzz::expect_parse_error_only([&] { mot3d::io::nuscenes::read_submission(path, kind); });
  return 0;
}
