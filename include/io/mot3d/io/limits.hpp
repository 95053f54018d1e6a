// Bounds on numbers read from files. Each is far above what any real sensor, dataset or
// vehicle produces, and low enough that no value can overflow a conversion, an index or
// an allocation. The readers reject a value outside its bound with `path:line: message`.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mot3d::io::limits {

/// Largest frame index accepted in any file (detections, labels, results, poses, seqmap):
/// 1,000,000 frames is 27.7 hours at 10 Hz. Frame numbers are parsed as 64-bit integers and
/// checked against this cap before they are stored, so they never wrap.
constexpr std::int64_t kMaxFrame = 1'000'000;
/// Largest track id in label/result files (fits an int, as the KITTI format).
constexpr std::int64_t kMaxTrackId = 1'000'000'000;
/// |x|, |y|, |z| of a box in the sensor/camera frame, metres (LiDAR range is < 1 km).
constexpr double kMaxSensorCoordinate_m = 10'000.0;
/// |x|, |y|, |z| of an ego pose in the world frame, metres (twice Earth's diameter).
constexpr double kMaxWorldCoordinate_m = 3.0e7;
/// Box length, width and height, metres (the longest road vehicles are < 60 m).
constexpr double kMaxBoxSize_m = 100.0;
/// |angle| before wrapping, radians.
constexpr double kMaxAngle_rad = 1000.0;
/// |score| of a detection or result (PointRCNN writes logits; a few tens at most).
constexpr double kMaxScore = 1.0e6;
/// Image coordinates, pixels.
constexpr double kMaxPixel = 1.0e6;
/// |time| of a pose, seconds (Unix time in seconds is ~1.8e9).
constexpr double kMaxTime_s = 1.0e11;
/// Text inputs larger than this are refused before being read (a 200 MB detection file is legal).
constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{2} << 30;  // 2 GiB
/// Points in one cloud (a 128-beam LiDAR gives ~2.6 M points per sweep).
constexpr std::uint64_t kMaxCloudPoints = 100'000'000;

}  // namespace mot3d::io::limits
