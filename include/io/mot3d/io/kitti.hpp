// KITTI tracking formats and the camera <-> ground-plane conversion.
//
// KITTI boxes live in the rectified camera-2 frame: x right, y down, z forward, with
// (x, y, z) the centre of the box's *bottom* face and rotation_y about the camera y axis
// (ry = 0: heading along camera +x). The tracker's ground-plane frame is the same
// origin with axes x_g = z_c (forward), y_g = -x_c (left), z_g = -y_c (up); the box
// centre is lifted by h/2 and yaw = -ry - pi/2. Both conversions are exact inverses.
#pragma once

#include "mot3d/types.hpp"

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mot3d::io {

/// A box in KITTI camera coordinates (fields h w l x y z ry of the text formats).
struct CameraBox {
  double h = 0, w = 0, l = 0;  ///< metres
  double x = 0, y = 0, z = 0;  ///< bottom-face centre, metres, camera frame
  double ry = 0;               ///< radians
};

Box3D camera_to_ground(const CameraBox& c);
CameraBox ground_to_camera(const Box3D& g);

/// One line of a KITTI tracking label or result file:
/// `frame track_id type truncated occluded alpha x1 y1 x2 y2 h w l x y z ry [score]`.
struct KittiObject {
  int frame = 0;
  int track_id = -1;
  std::string type;    ///< as written: Car, Van, Pedestrian, DontCare, ...
  double truncated = 0;
  int occluded = 0;
  double alpha = 0;
  Box2D image_box;
  CameraBox box;
  std::optional<double> score;  ///< 18th field, absent in label files
};

/// Reads a label_02 / result file. Throws ParseError(path:line) on malformed lines,
/// non-finite numbers, negative sizes, frames going backwards. A missing file throws too.
std::vector<KittiObject> read_kitti_tracking(const std::string& path);
/// Same, from text already in memory (`name` is used in error messages).
std::vector<KittiObject> parse_kitti_tracking(const std::string& text, const std::string& name);
/// One line in the tracking format, without a trailing newline.
std::string format_kitti_object(const KittiObject& o);
/// Writes objects atomically (temporary file, then rename).
void write_kitti_tracking(const std::string& path, const std::vector<KittiObject>& objects);

/// One detection of the AB3DMOT / PointRCNN files
/// `frame, type_id, x1, y1, x2, y2, score, h, w, l, x, y, z, rot_y, alpha`.
struct KittiDetection {
  int frame = 0;
  Detection detection;  ///< box converted to the ground-plane frame, image box kept
  double alpha = 0;
};

/// Type ids of the detection files: 1 Pedestrian, 2 Car, 3 Cyclist.
Category category_from_kitti_type_id(int id);
/// The inverse; 0 for Unknown.
int kitti_type_id(Category c);
/// Reads a detection file; throws ParseError on malformed input, non-finite values,
/// negative sizes or unsorted frames.
std::vector<KittiDetection> read_kitti_detections(const std::string& path);
std::vector<KittiDetection> parse_kitti_detections(const std::string& text, const std::string& name);
/// One detection line (alpha recomputed from the box), without a trailing newline.
std::string format_kitti_detection(const KittiDetection& d);
/// Writes detections atomically, in the order given.
void write_kitti_detections(const std::string& path, const std::vector<KittiDetection>& detections);
/// The detection as write_kitti_detections writes it and read_kitti_detections reads it
/// back (rounded to the file's 4 decimals), so that what flows in memory equals the file.
KittiDetection as_written(const KittiDetection& detection);

/// Calibration of one sequence (calib/SSSS.txt): P2 (3x4), R_rect (3x3), Tr_velo_cam (3x4).
struct KittiCalib {
  Eigen::Matrix<double, 3, 4> P2 = Eigen::Matrix<double, 3, 4>::Zero();
  Eigen::Matrix3d R_rect = Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 3, 4> Tr_velo_cam = Eigen::Matrix<double, 3, 4>::Zero();
};
KittiCalib read_kitti_calib(const std::string& path);
/// Calibration text with P0..P3 all equal to P2 (one camera), R_rect, Tr_velo_cam and an
/// identity Tr_imu_velo; read_kitti_calib reads it back exactly (%.12e).
std::string format_kitti_calib(const KittiCalib& calib);
void write_kitti_calib(const std::string& path, const KittiCalib& calib);
/// The 8 corners of a camera box projected with P2, clipped to the image (1242x375 by
/// default); nullopt when the box is entirely behind the camera.
std::optional<Box2D> project_to_image(const CameraBox& box, const KittiCalib& calib,
                                      double width = 1242, double height = 375);
/// The 2D box the seed code writes: bounds of the 8 corners projected with P2 * R0_rect
/// (it rectifies the already rectified box once more), not clipped to the image, whatever their
/// depth, but bounded to +-limits::kMaxPixel (what the reader accepts); nullopt only when a
/// corner lies in the camera plane.
std::optional<Box2D> seed_code_image_box(const CameraBox& box, const KittiCalib& calib);
/// Observation angle alpha = ry - atan2(x, z)... wrapped, as KITTI defines it.
double observation_angle(const CameraBox& box);
/// Velodyne (x fwd, y left, z up) point -> rectified camera frame.
Eigen::Vector3d velo_to_camera(const Eigen::Vector3d& p, const KittiCalib& calib);

/// Lists `SSSS.txt` sequence names (without extension) in a folder, sorted.
std::vector<std::string> list_sequences(const std::string& dir);

}  // namespace mot3d::io
