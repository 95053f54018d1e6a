// Ego poses, one line per frame: `frame time_s x y z yaw` = world <- ego
// (metres, seconds, radians; ground-plane world frame). '#' starts a comment.
#pragma once

#include "mot3d/types.hpp"

#include <map>
#include <string>

namespace mot3d::io {

struct StampedPose {
  double time = 0;  ///< seconds
  EgoPose pose;
};

/// Frame index -> pose. Throws ParseError on malformed lines, non-finite values,
/// frames or times that do not increase.
std::map<int, StampedPose> read_poses(const std::string& path);
void write_poses(const std::string& path, const std::map<int, StampedPose>& poses);
/// The pose as write_poses writes it and read_poses reads it back (rounded to the file's
/// precision): what flows in memory equals what a later run reads from the file.
StampedPose as_written(const StampedPose& pose);

}  // namespace mot3d::io
