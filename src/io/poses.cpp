#include "mot3d/io/poses.hpp"

#include "mot3d/io/atomic_file.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/io/text_format.hpp"
#include "text_fields.hpp"

#include <cstdio>
#include <stdexcept>

namespace mot3d::io {

std::map<int, StampedPose> read_poses(const std::string& path) {
  const std::string text = detail::read_text_file(path);
  std::map<int, StampedPose> out;
  int last_frame = -1;
  double last_time = 0;
  detail::for_each_line(text, [&](std::size_t ln, std::string_view line) {
    if (line.find_first_not_of(" \t") != std::string_view::npos && line[line.find_first_not_of(" \t")] == '#')
      return;
    const auto f = detail::split_fields(line, ' ');
    if (f.size() != 6) throw ParseError(path, ln, "expected 6 fields (frame time x y z yaw), got " + std::to_string(f.size()));
    const int frame = detail::to_frame(f[0], path, ln);
    const double w = limits::kMaxWorldCoordinate_m;
    StampedPose p;
    p.time = detail::to_double_in(f[1], path, ln, "time", -limits::kMaxTime_s, limits::kMaxTime_s);
    p.pose.x = detail::to_double_in(f[2], path, ln, "x", -w, w);
    p.pose.y = detail::to_double_in(f[3], path, ln, "y", -w, w);
    p.pose.z = detail::to_double_in(f[4], path, ln, "z", -w, w);
    p.pose.yaw = detail::to_double_in(f[5], path, ln, "yaw", -limits::kMaxAngle_rad, limits::kMaxAngle_rad);
    if (frame <= last_frame) throw ParseError(path, ln, "frames must increase");
    if (!out.empty() && p.time <= last_time) throw ParseError(path, ln, "times must increase");
    last_frame = frame;
    last_time = p.time;
    out[frame] = p;
  });
  return out;
}

namespace {

// The one line format, shared by the writer and as_written.
constexpr const char* kPoseFields = "%.6f %.6f %.6f %.6f %.8f";

}  // namespace

void write_poses(const std::string& path, const std::map<int, StampedPose>& poses) {
  AtomicFile f(path);
  f.stream() << "# frame time_s x_m y_m z_m yaw_rad (world <- ego)\n";
  for (const auto& [frame, p] : poses)
    f.stream() << frame << ' ' << format_text(kPoseFields, p.time, p.pose.x, p.pose.y, p.pose.z, p.pose.yaw) << '\n';
  f.commit();
}

StampedPose as_written(const StampedPose& p) {
  const std::string text = format_text(kPoseFields, p.time, p.pose.x, p.pose.y, p.pose.z, p.pose.yaw);
  StampedPose q;
  if (std::sscanf(text.c_str(), "%lf %lf %lf %lf %lf", &q.time, &q.pose.x, &q.pose.y, &q.pose.z, &q.pose.yaw) != 5)
    throw std::logic_error("as_written: pose not formatted");
  return q;
}

}  // namespace mot3d::io
