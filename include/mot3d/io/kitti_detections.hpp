// Writer of the AB3DMOT / PointRCNN detection files that read_kitti_detections reads:
// `frame,type_id,x1,y1,x2,y2,score,h,w,l,x,y,z,rot_y,alpha`, camera frame, one per line.
#pragma once

#include "mot3d/io/kitti.hpp"

#include <string>
#include <vector>

namespace mot3d::io {

/// Type id of the detection files (1 Pedestrian, 2 Car, 3 Cyclist; 0 otherwise).
int kitti_type_id(Category c);
/// One line, no newline; the box is converted from the ground-plane frame.
std::string format_kitti_detection(int frame, const Detection& d);
/// Writes the file atomically (an empty vector gives an empty file).
void write_kitti_detections(const std::string& path, const std::vector<KittiDetection>& detections);

}  // namespace mot3d::io
