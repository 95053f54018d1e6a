// Ray casting of a spinning multi-beam LiDAR against flat ground and upright boxes.
//
// Objects are given in the sensor frame (origin at the LiDAR, x forward, y left, z up) as
// an oriented bounding box plus parts (axis-aligned boxes in the object frame). Culling:
// each object covers an interval of azimuth columns and of beams, computed from its
// bounding circle and height; a ray is tested only against the objects listed for its
// column and beam, and only against the parts of those whose bounding box it hits.
#pragma once

#include "mot3d/sim/scenario.hpp"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace mot3d::sim {

class Rng;

/// An axis-aligned box in an object's frame (metres).
struct Part {
  Eigen::Vector3d min, max;
};

struct CastObject {
  double x = 0, y = 0, z = 0;  ///< centre of the bounding box, sensor frame, metres
  double yaw = 0;              ///< radians
  double l = 1, w = 1, h = 1;  ///< bounding box, metres
  std::vector<Part> parts;     ///< empty: the bounding box itself
  double reflectivity = 0.5;
};

/// Parts of a shape of bounding size l x w x h, centred on the origin.
std::vector<Part> make_parts(Shape shape, double l, double w, double h);

/// Distance along the unit ray origin + t*dir (sensor frame) to the first surface of the
/// object, if any, with t in (0, max_t].
std::optional<double> intersect(const CastObject& o, const Eigen::Vector3d& origin,
                                const Eigen::Vector3d& dir, double max_t);
/// Distance to the ground plane z = ground_z along the ray, if it descends to it.
std::optional<double> intersect_ground(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                       double ground_z, double max_t);

/// Unit direction of beam b (0 = lowest) at column c (0 = forward, counter-clockwise).
Eigen::Vector3d ray_direction(const LidarConfig& lidar, int beam, int column);

struct Scan {
  /// x y z intensity per return, float32, sensor frame (the KITTI .bin layout).
  std::vector<float> points;
  /// Per object: returned points (after dropout), rays whose first hit is the object
  /// (before dropout) and rays that would hit it if nothing else were there.
  std::vector<int> returned, first_hits, potential_hits;
  std::size_t num_points() const { return points.size() / 4; }
};

/// One revolution. Ground at z = -lidar.height. `with_points` false only counts hits
/// (labels and detections without writing clouds); noise draws are the same either way.
Scan cast_scan(const LidarConfig& lidar, const std::vector<CastObject>& objects, Rng& rng,
               bool with_points = true);

}  // namespace mot3d::sim
