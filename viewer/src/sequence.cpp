#include "mot3d/scene/sequence.hpp"

namespace mot3d::viewer {

std::vector<FrameInput> scene_inputs(std::vector<io::SequenceFrame>&& frames) {
  std::vector<FrameInput> out(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) static_cast<io::SequenceFrame&>(out[i]) = std::move(frames[i]);
  frames.clear();
  return out;
}

std::vector<FrameInput> scene_inputs(const io::Sequence& seq) {
  std::vector<io::SequenceFrame> copy = seq.frames;
  return scene_inputs(std::move(copy));
}

std::shared_ptr<const pointcloud::PointCloud> load_frame_points(const io::Sequence& seq, const io::SequenceFrame& frame,
                                                                const PointStyle& style) {
  const auto it = seq.cloud_files.find(frame.frame);
  if (it == seq.cloud_files.end()) return nullptr;
  return prepare_points(pointcloud::read_point_cloud(it->second), io::scene_from_sensor(seq, frame), style);
}

std::shared_ptr<const pointcloud::PointCloud> prepare_points(pointcloud::PointCloud cloud,
                                                             const Eigen::Isometry3d& scene_from_sensor,
                                                             const PointStyle& style) {
  if (style.min_range_m > 0 || style.max_range_m < 1e4) {
    pointcloud::CropBox box;
    box.min_range_m = static_cast<float>(style.min_range_m);
    box.max_range_m = static_cast<float>(style.max_range_m);
    cloud = pointcloud::crop(cloud, box);
  }
  if (style.voxel_m > 0) cloud = pointcloud::voxel_downsample(cloud, static_cast<float>(style.voxel_m));
  pointcloud::transform(cloud, scene_from_sensor);
  return std::make_shared<const pointcloud::PointCloud>(std::move(cloud));
}

}  // namespace mot3d::viewer
