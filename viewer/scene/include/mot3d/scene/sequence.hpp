// What the renderer takes from the sequence model (io/sequence.hpp): the scene input of
// each frame, and its cloud read for drawing. No layout rule and no frame transform of
// its own: files and transforms come from io.
#pragma once

#include "mot3d/io/sequence.hpp"
#include "mot3d/pointcloud/pointcloud.hpp"
#include "mot3d/scene/scene.hpp"

#include <memory>
#include <vector>

namespace mot3d::viewer {

/// The scene input of every frame of a sequence (clouds not read), taking the frames over.
std::vector<FrameInput> scene_inputs(std::vector<io::SequenceFrame>&& frames);
/// The same from a sequence kept elsewhere (its frames copied).
std::vector<FrameInput> scene_inputs(const io::Sequence& sequence);

/// Reads a frame's cloud (null when it has none), crops / downsamples it as styled and
/// moves it into the scene frame by io::scene_from_sensor.
std::shared_ptr<const pointcloud::PointCloud> load_frame_points(const io::Sequence& sequence,
                                                                const io::SequenceFrame& frame,
                                                                const PointStyle& style);

/// A cloud as drawn: cropped and downsampled as styled (in its sensor frame), then moved
/// by `scene_from_sensor`.
std::shared_ptr<const pointcloud::PointCloud> prepare_points(pointcloud::PointCloud cloud,
                                                             const Eigen::Isometry3d& scene_from_sensor,
                                                             const PointStyle& style);

}  // namespace mot3d::viewer
