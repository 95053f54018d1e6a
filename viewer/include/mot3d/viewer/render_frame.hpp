// One frame to RGB pixels, for callers that hold the data in memory (the Python package):
// the scene builder and renderer of `mot3d render`, without files or a sequence.
#pragma once

#include "mot3d/scene/image.hpp"
#include "mot3d/scene/scene.hpp"
#include "mot3d/scene/style.hpp"

namespace mot3d::viewer {

/// Draws `in` as `mot3d render` draws a sequence's first frame (no trails yet, camera on the
/// ego, ground height from the style or estimated from this frame) into width x height
/// pixels (16 .. 16384 each; std::invalid_argument otherwise). Thread-safe: each call makes
/// its own GL context.
Image render_frame_rgb(const FrameInput& in, const Style& style, int width, int height);

}  // namespace mot3d::viewer
