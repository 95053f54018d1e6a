// Tracks two cars driving side by side for 2 s (10 Hz) with the installed mot3d
// library, then writes the reported boxes as KITTI tracking lines on stdout.
// Newborn tracklets are not reported, so 2 cars x 19 frames = 38 lines. Exit status 0
// only if both cars keep one identity each for the whole run.
#include <mot3d/io/kitti.hpp>
#include <mot3d/tracker.hpp>

#include <cstdio>
#include <set>
#include <vector>

int main() {
  mot3d::Tracker tracker(mot3d::preset("kitti"));
  std::vector<mot3d::io::KittiObject> lines;
  std::set<std::int64_t> ids[2];
  for (int frame = 0; frame < 20; ++frame) {
    const double t = frame * 0.1;  // seconds
    std::vector<mot3d::Detection> dets;
    for (int lane = 0; lane < 2; ++lane) {
      mot3d::Detection d;
      d.category = mot3d::Category::Car;
      d.score = 0.9;
      d.box = {10.0 + 8.0 * t, lane * 3.5, 0.8, 4.2, 1.8, 1.6, 0.0};  // metres, radians
      dets.push_back(d);
    }
    for (const auto& r : tracker.step(frame, t, dets).tracks) {
      if (!r.reported) continue;
      ids[r.box.y > 1.75 ? 1 : 0].insert(r.id);
      mot3d::io::KittiObject o;
      o.frame = frame;
      o.track_id = static_cast<int>(r.id);
      o.type = "Car";
      o.box = mot3d::io::ground_to_camera(r.box);
      o.alpha = mot3d::io::observation_angle(o.box);
      o.score = r.score;
      lines.push_back(o);
    }
  }
  for (const auto& o : lines) std::printf("%s\n", mot3d::io::format_kitti_object(o).c_str());
  const bool ok = ids[0].size() == 1 && ids[1].size() == 1 && *ids[0].begin() != *ids[1].begin();
  std::fprintf(stderr, "track_two_cars: %zu lines, identities %zu + %zu: %s\n", lines.size(), ids[0].size(),
               ids[1].size(), ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
