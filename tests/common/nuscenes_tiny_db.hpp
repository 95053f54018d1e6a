// A hand-made two-scene nuScenes database for tests (tests/io, tests/viewer): 3 + 2 samples,
// LIDAR_TOP keyframes, a CAM_FRONT keyframe and a LIDAR_TOP sweep (whose poses must not be
// used), rows of sample/sample_data shuffled.
//   scene-a: samples tok(7, 0..2); scene-b: tok(7, 3..4); sample i at 1 s + 0.5 s * i.
//   LIDAR_TOP keyframe of sample i: ego at (10 i, 20, 0) m, yaw +90 deg; sensor at
//   (0.9, 0, 1.8) m in the ego frame, not rotated; file samples/LIDAR_TOP/<token>.pcd.bin
//   (not written).
//   Annotations: a car (instance tok(10, 0)) at (12, 21.5, 0.8) in sample 0 and (13, 21.5,
//   0.8) in sample 1, size [1.9, 4.5, 1.6], yaw 45 deg; a bicycle rack at (5, 21.5) in
//   sample 1.
#pragma once

#include "nuscenes_tokens.hpp"
#include "shared_data.hpp"

#include <filesystem>
#include <fstream>
#include <string>

namespace mot3d::test {

namespace tiny_nuscenes_detail {

inline std::string tok(int kind, int i) { return token_text(kind, i); }

inline void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace tiny_nuscenes_detail

/// Writes the database into a fresh temp_dir(name); returns the dataroot (tables in
/// DATAROOT/v1.0-tiny).
inline std::string write_tiny_nuscenes_db(const std::string& name) {
  using tiny_nuscenes_detail::tok;
  using tiny_nuscenes_detail::write;
  const std::string root = temp_dir(name), v = root + "/v1.0-tiny";
  std::filesystem::create_directories(v);
  write(v + "/category.json", "[{\"token\":\"" + tok(1, 0) + "\",\"name\":\"vehicle.car\",\"description\":\"\"},"
                              "{\"token\":\"" + tok(1, 1) + "\",\"name\":\"static_object.bicycle_rack\",\"description\":\"\",\"index\":3}]");
  write(v + "/attribute.json", "[{\"token\":\"" + tok(2, 0) + "\",\"name\":\"vehicle.moving\",\"description\":\"\"}]");
  write(v + "/visibility.json", "[{\"token\":\"4\",\"level\":\"v80-100\",\"description\":\"\"}]");
  write(v + "/sensor.json", "[{\"token\":\"" + tok(3, 0) + "\",\"channel\":\"LIDAR_TOP\",\"modality\":\"lidar\"},"
                            "{\"token\":\"" + tok(3, 1) + "\",\"channel\":\"CAM_FRONT\",\"modality\":\"camera\"}]");
  write(v + "/calibrated_sensor.json",
        "[{\"token\":\"" + tok(4, 0) + "\",\"sensor_token\":\"" + tok(3, 0) +
            "\",\"translation\":[0.9,0,1.8],\"rotation\":[1,0,0,0],\"camera_intrinsic\":[]},"
            "{\"token\":\"" + tok(4, 1) + "\",\"sensor_token\":\"" + tok(3, 1) +
            "\",\"translation\":[1.5,0,1.5],\"rotation\":[0.5,-0.5,0.5,-0.5],\"camera_intrinsic\":[[1,0,0],[0,1,0],[0,0,1]]}]");
  write(v + "/log.json", "[{\"token\":\"" + tok(6, 0) + "\",\"logfile\":\"n000-tiny\",\"vehicle\":\"n000\",\"date_captured\":\"2018-08-01\",\"location\":\"boston-seaport\"}]");
  write(v + "/scene.json",
        "[{\"token\":\"" + tok(5, 0) + "\",\"log_token\":\"" + tok(6, 0) + "\",\"nbr_samples\":3,\"first_sample_token\":\"" +
            tok(7, 0) + "\",\"last_sample_token\":\"" + tok(7, 2) + "\",\"name\":\"scene-a\",\"description\":\"x\"},"
            "{\"token\":\"" + tok(5, 1) + "\",\"log_token\":\"" + tok(6, 0) + "\",\"nbr_samples\":2,\"first_sample_token\":\"" +
            tok(7, 3) + "\",\"last_sample_token\":\"" + tok(7, 4) + "\",\"name\":\"scene-b\",\"description\":\"\"}]");
  auto sample = [&](int i, int scene, int prev, int next) {
    return "{\"token\":\"" + tok(7, i) + "\",\"timestamp\":" + std::to_string(1000000 + 500000 * i) + ",\"prev\":\"" +
           (prev < 0 ? "" : tok(7, prev)) + "\",\"next\":\"" + (next < 0 ? "" : tok(7, next)) + "\",\"scene_token\":\"" +
           tok(5, scene) + "\"}";
  };
  write(v + "/sample.json", "[\n" + sample(2, 0, 1, -1) + ",\n" + sample(0, 0, -1, 1) + ",\n" + sample(4, 1, 3, -1) + ",\n" +
                                sample(1, 0, 0, 2) + ",\n" + sample(3, 1, -1, 4) + "\n]\n");
  std::string sd = "[", ep = "[";
  int d = 0;
  auto data = [&](int smp, int calib, bool key, double x) {
    if (d) {
      sd += ",\n";
      ep += ",\n";
    }
    sd += "{\"token\":\"" + tok(8, d) + "\",\"sample_token\":\"" + tok(7, smp) + "\",\"ego_pose_token\":\"" + tok(9, d) +
          "\",\"calibrated_sensor_token\":\"" + tok(4, calib) + "\",\"timestamp\":" + std::to_string(1000000 + 500000 * smp) +
          ",\"fileformat\":\"pcd\",\"is_key_frame\":" + (key ? "true" : "false") +
          ",\"height\":0,\"width\":0,\"filename\":\"samples/LIDAR_TOP/" + tok(8, d) + ".pcd.bin\",\"prev\":\"\",\"next\":\"\"}";
    ep += "{\"token\":\"" + tok(9, d) + "\",\"timestamp\":1,\"rotation\":[0.7071067811865476,0,0,0.7071067811865476],"
          "\"translation\":[" + std::to_string(x) + ",20,0]}";
    ++d;
  };
  for (int smp : {3, 0, 4, 2, 1}) {
    data(smp, 1, true, 999);       // camera keyframe
    data(smp, 0, false, 888);      // lidar sweep
    data(smp, 0, true, 10.0 * smp);  // the LIDAR_TOP keyframe
  }
  write(v + "/sample_data.json", sd + "]");
  write(v + "/ego_pose.json", ep + "]");
  write(v + "/instance.json", "[{\"token\":\"" + tok(10, 0) + "\",\"category_token\":\"" + tok(1, 0) +
                                  "\",\"nbr_annotations\":2,\"first_annotation_token\":\"" + tok(11, 0) +
                                  "\",\"last_annotation_token\":\"" + tok(11, 1) + "\"},"
                                  "{\"token\":\"" + tok(10, 1) + "\",\"category_token\":\"" + tok(1, 1) +
                                  "\",\"nbr_annotations\":1,\"first_annotation_token\":\"" + tok(11, 2) +
                                  "\",\"last_annotation_token\":\"" + tok(11, 2) + "\"}]");
  auto ann = [&](int i, int smp, int inst, int prev, int next, double x) {
    return "{\n\"token\": \"" + tok(11, i) + "\",\n\"sample_token\": \"" + tok(7, smp) + "\",\n\"instance_token\": \"" +
           tok(10, inst) + "\",\n\"visibility_token\": \"4\",\n\"attribute_tokens\": [\"" + tok(2, 0) +
           "\"],\n\"translation\": [" + std::to_string(x) + ", 21.5, 0.8],\n\"size\": [1.9, 4.5, 1.6],\n"
           "\"rotation\": [0.9238795325112867, 0.0, 0.0, 0.3826834323650898],\n\"prev\": \"" +
           (prev < 0 ? "" : tok(11, prev)) + "\",\n\"next\": \"" + (next < 0 ? "" : tok(11, next)) +
           "\",\n\"num_lidar_pts\": 12,\n\"num_radar_pts\": 1\n}";
  };
  write(v + "/sample_annotation.json", "[\n" + ann(1, 1, 0, 0, -1, 13) + ",\n" + ann(2, 1, 1, -1, -1, 5) + ",\n" +
                                           ann(0, 0, 0, -1, 1, 12) + "\n]\n");
  return root;
}

}  // namespace mot3d::test
