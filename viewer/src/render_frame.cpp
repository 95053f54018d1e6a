#include "mot3d/viewer/render_frame.hpp"

#include "mot3d/scene/label_layout.hpp"
#include "mot3d/viewer/renderer.hpp"

#include <stdexcept>

namespace mot3d::viewer {

Image render_frame_rgb(const FrameInput& in, const Style& style, int width, int height) {
  if (width < 16 || height < 16 || width > 16384 || height > 16384)
    throw std::invalid_argument("size must be between 16x16 and 16384x16384 pixels");
  TrailBook trails(style.tracks.trail_frames);
  trails.update(in, style);
  CameraRig rig;
  rig.update(in.ego, in.time, style.camera);
  const double ground_z = style.ground_z_m.value_or(estimate_ground_z({in}, in.points.get()));
  Renderer renderer(width, height);
  FrameDrawing d = build_frame(in, trails, rig.framing(), ground_z, style, width, height);
  LabelLayout().layout(d);
  return renderer.render(d);
}

}  // namespace mot3d::viewer
