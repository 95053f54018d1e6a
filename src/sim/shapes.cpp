// Simple shapes made of a few boxes: they give LiDAR returns a recognisable outline
// (wheels, bonnet below the cabin) at almost no cost.
#include "mot3d/sim/raycast.hpp"

#include <algorithm>

namespace mot3d::sim {

namespace {

// A part given as fractions [0, 1] of the bounding box along x (rear to front), y
// (right to left) and z (bottom to top).
Part frac(double l, double w, double h, double x0, double x1, double y0, double y1, double z0,
          double z1) {
  return {Eigen::Vector3d((x0 - 0.5) * l, (y0 - 0.5) * w, (z0 - 0.5) * h),
          Eigen::Vector3d((x1 - 0.5) * l, (y1 - 0.5) * w, (z1 - 0.5) * h)};
}

}  // namespace

std::vector<Part> make_parts(Shape shape, double l, double w, double h) {
  switch (shape) {
    case Shape::Box:
      return {frac(l, w, h, 0, 1, 0, 1, 0, 1)};
    case Shape::Car:
      return {frac(l, w, h, 0, 1, 0, 1, 0.2, 0.6),         // body
              frac(l, w, h, 0.2, 0.72, 0.05, 0.95, 0.6, 1),  // cabin
              frac(l, w, h, 0.1, 0.28, 0, 0.15, 0, 0.2),     // wheels
              frac(l, w, h, 0.1, 0.28, 0.85, 1, 0, 0.2),
              frac(l, w, h, 0.72, 0.9, 0, 0.15, 0, 0.2),
              frac(l, w, h, 0.72, 0.9, 0.85, 1, 0, 0.2)};
    case Shape::Truck:
      return {frac(l, w, h, 0, 0.74, 0, 1, 0.15, 1),         // box body
              frac(l, w, h, 0.76, 1, 0.03, 0.97, 0.15, 0.8), // cab
              frac(l, w, h, 0.05, 0.16, 0, 0.12, 0, 0.15),   // wheels
              frac(l, w, h, 0.05, 0.16, 0.88, 1, 0, 0.15),
              frac(l, w, h, 0.55, 0.66, 0, 0.12, 0, 0.15),
              frac(l, w, h, 0.55, 0.66, 0.88, 1, 0, 0.15),
              frac(l, w, h, 0.82, 0.93, 0, 0.12, 0, 0.15),
              frac(l, w, h, 0.82, 0.93, 0.88, 1, 0, 0.15)};
    case Shape::Van:
      return {frac(l, w, h, 0, 1, 0, 1, 0.15, 1),            // body, cab included
              frac(l, w, h, 0.08, 0.22, 0, 0.1, 0, 0.15),    // wheels
              frac(l, w, h, 0.08, 0.22, 0.9, 1, 0, 0.15),
              frac(l, w, h, 0.75, 0.89, 0, 0.1, 0, 0.15),
              frac(l, w, h, 0.75, 0.89, 0.9, 1, 0, 0.15)};
    case Shape::Tree: {
      // Trunk of at most 0.4 m under a crown that starts at 35 % of the height; the crown
      // is two crossed boxes, so that its outline is rounder than one box.
      const double tx = std::min(0.4, 0.3 * l) / l, ty = std::min(0.4, 0.3 * w) / w;
      return {frac(l, w, h, 0.5 - tx / 2, 0.5 + tx / 2, 0.5 - ty / 2, 0.5 + ty / 2, 0, 0.4),
              frac(l, w, h, 0, 1, 0.15, 0.85, 0.35, 0.95),
              frac(l, w, h, 0.15, 0.85, 0, 1, 0.45, 1)};
    }
    case Shape::Sign: {
      // A post of at most 0.1 m under a plate that fills the top quarter (l: thickness).
      const double py = std::min(0.1, 0.5 * w) / w;
      return {frac(l, w, h, 0, 1, 0.5 - py / 2, 0.5 + py / 2, 0, 0.75), frac(l, w, h, 0, 1, 0, 1, 0.75, 1)};
    }
    case Shape::Person:
      // Facing +x: two legs (a hand's width apart) under a torso and a head.
      return {frac(l, w, h, 0.3, 0.6, 0.15, 0.45, 0, 0.5),      // legs
              frac(l, w, h, 0.3, 0.6, 0.55, 0.85, 0, 0.5),
              frac(l, w, h, 0.3, 0.7, 0.1, 0.9, 0.5, 0.82),     // torso and arms
              frac(l, w, h, 0.35, 0.65, 0.35, 0.65, 0.82, 1)};  // head
    case Shape::Cyclist:
      // Riding towards +x: two thin wheels and the frame in the middle plane, a foot on a
      // pedal to one side, the rider's legs, torso, head and the handlebar.
      return {frac(l, w, h, 0, 0.38, 0.46, 0.54, 0, 0.39),      // rear wheel
              frac(l, w, h, 0.62, 1, 0.46, 0.54, 0, 0.39),      // front wheel
              frac(l, w, h, 0.2, 0.75, 0.46, 0.54, 0.25, 0.5),  // frame
              frac(l, w, h, 0.4, 0.5, 0.3, 0.38, 0.15, 0.3),    // foot on the pedal
              frac(l, w, h, 0.35, 0.55, 0.3, 0.7, 0.3, 0.55),   // legs
              frac(l, w, h, 0.3, 0.6, 0.2, 0.8, 0.55, 0.85),    // torso
              frac(l, w, h, 0.5, 0.65, 0.38, 0.62, 0.85, 1),    // head
              frac(l, w, h, 0.75, 0.8, 0.1, 0.9, 0.55, 0.6)};   // handlebar
    case Shape::Shelter:
      // Open towards +y (the kerb): roof, back wall and two side panels that stop 10 cm
      // above the ground (glass panels on posts).
      return {frac(l, w, h, 0, 1, 0, 1, 0.93, 1),
              frac(l, w, h, 0, 1, 0, 0.06, 0.05, 0.93),
              frac(l, w, h, 0, 0.03, 0.06, 0.7, 0.05, 0.93),
              frac(l, w, h, 0.97, 1, 0.06, 0.7, 0.05, 0.93)};
  }
  return {frac(l, w, h, 0, 1, 0, 1, 0, 1)};
}

}  // namespace mot3d::sim
