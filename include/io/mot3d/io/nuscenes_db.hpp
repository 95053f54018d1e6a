// nuScenes database reader (the devkit's JSON tables, schema of docs/nuscenes.md).
//
// Only what tracking and its evaluation need is kept, compactly: scenes, samples,
// the LIDAR_TOP keyframe sample_data of each sample and its ego pose, the calibrated
// sensor of that keyframe, every sample_annotation, instance, category, attribute and
// visibility. Tables are streamed record by record (memory grows with what is kept,
// not with the file size), so the ~400 MB sample_annotation.json of v1.0-trainval loads
// in a few hundred MB.
//
// Frames: everything is kept as nuScenes gives it, in the global frame (metres,
// quaternions [w, x, y, z], timestamps in microseconds). nuscenes_frames.hpp converts
// to the tracker's ground-plane frame.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace mot3d::io::nuscenes {

/// A nuScenes token: 32 hex digits, stored as 16 bytes. `set` is false for "" (end of a
/// prev/next chain).
struct Token {
  std::array<std::uint8_t, 16> bytes{};
  bool set = false;
  bool operator==(const Token& o) const { return set == o.set && bytes == o.bytes; }
  bool operator!=(const Token& o) const { return !(*this == o); }
  std::string str() const;  ///< 32 lower-case hex digits, "" when unset
};

/// Parses "" (unset) or 32 hex digits; false for anything else.
bool parse_token(std::string_view text, Token& out);

struct TokenHash {
  std::size_t operator()(const Token& t) const noexcept;
};

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  ///< w, x, y, z

struct Scene {
  Token token, log_token, first_sample, last_sample;
  std::string name, description;
  int nbr_samples = 0;
  std::vector<int> samples;  ///< indices into Database::samples, first -> next -> ... -> last
};

struct Sample {
  Token token, scene_token, prev, next;
  std::int64_t timestamp_us = 0;
  int scene = -1;                ///< index into Database::scenes
  int lidar_top = -1;            ///< index into Database::keyframes (LIDAR_TOP keyframe)
  std::vector<int> annotations;  ///< indices into Database::annotations, in file order
};

/// A LIDAR_TOP keyframe sample_data record with its ego pose and sensor calibration.
struct LidarKeyframe {
  Token token, sample_token;
  std::int64_t timestamp_us = 0;
  std::string filename;      ///< relative to the dataroot (samples/LIDAR_TOP/....pcd.bin)
  Vec3 ego_translation{};    ///< global <- ego, metres
  Quat ego_rotation{1, 0, 0, 0};
  Vec3 sensor_translation{}; ///< ego <- sensor, metres
  Quat sensor_rotation{1, 0, 0, 0};
  int sample = -1;
};

struct Annotation {
  Token token, sample_token, instance_token;
  Vec3 translation{};  ///< box centre, global frame, metres
  Vec3 size{};         ///< width, length, height, metres
  Quat rotation{1, 0, 0, 0};
  int num_lidar_pts = 0, num_radar_pts = 0;
  int sample = -1, instance = -1, category = -1, visibility = -1;
  int prev = -1, next = -1;             ///< indices into Database::annotations
  std::uint32_t attributes_begin = 0;   ///< range in Database::annotation_attributes
  std::uint8_t attributes_count = 0;
};

struct Instance {
  Token token, category_token;
  int category = -1, nbr_annotations = 0;
};

struct Category {
  Token token;
  std::string name, description;
  int index = -1;  ///< nuScenes-lidarseg index, -1 if absent
};

struct Attribute {
  Token token;
  std::string name, description;
};

struct Visibility {
  std::string token, level, description;  ///< tokens are "1".."4", not hex
};

struct Database {
  std::string dataroot, version;
  std::vector<Scene> scenes;
  std::vector<Sample> samples;
  std::vector<LidarKeyframe> keyframes;
  std::vector<Annotation> annotations;
  std::vector<Instance> instances;
  std::vector<Category> categories;
  std::vector<Attribute> attributes;
  std::vector<Visibility> visibilities;
  std::vector<int> annotation_attributes;  ///< indices into attributes

  /// Index of the record with this token, -1 if there is none.
  int sample_index(const Token& t) const;
  int sample_index(std::string_view token) const;
  int scene_index_by_name(const std::string& name) const;
  int annotation_index(const Token& t) const;
  const Category* category_of(const Annotation& a) const;
  const LidarKeyframe& lidar_of(const Sample& s) const { return keyframes[static_cast<std::size_t>(s.lidar_top)]; }

  std::unordered_map<Token, int, TokenHash> sample_by_token, annotation_by_token;
};

/// Loads DATAROOT/VERSION/*.json. Throws ParseError("path:line: message") on malformed
/// tables or broken references (naming the record), std::runtime_error when a file is
/// missing.
Database load_database(const std::string& dataroot, const std::string& version);

/// Scene indices for a comma-free list of names; throws std::invalid_argument naming an
/// unknown scene.
std::vector<int> scenes_by_name(const Database& db, const std::vector<std::string>& names);

/// The scenes to work on: `names` if given, else split `split` (read_split) if given, else
/// every scene in table order. Throws std::invalid_argument when both are given.
std::vector<int> select_scenes(const Database& db, const std::vector<std::string>& names, const std::string& split);

/// Scene names of split NAME from DATAROOT/VERSION/splits.json ({"name": [scene, ...]}, the
/// devkit's custom-split file). Throws when the file or the split is missing.
std::vector<std::string> read_split(const std::string& dataroot, const std::string& version, const std::string& name);

}  // namespace mot3d::io::nuscenes
