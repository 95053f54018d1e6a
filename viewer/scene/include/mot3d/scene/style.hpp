// Everything that decides how a frame looks, with defaults; loaded from one YAML file
// (examples/style/default.yaml lists every key). Lengths in metres, sizes in pixels,
// colours as [r, g, b] with 0..255 components.
#pragma once

#include "mot3d/names.hpp"
#include "mot3d/scene/image.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mot3d::viewer {

enum class ViewMode { Bev, Chase, Both };
enum class PointColoring { Height, Intensity, Range, Solid };
enum class TrackColoring { Confidence, Id, Class };
enum class TrackSelection { All, Reported };
enum class CameraFollow { Fixed, Smooth };
enum class LabelSelection { None, High, All };
enum class LabelField { Id, Class, Confidence, Speed };

/// bev, chase, both
const NameTable<ViewMode>& view_mode_names();
/// confidence, identity (also "id"), class
const NameTable<TrackColoring>& track_coloring_names();
/// id, class, confidence, speed
const NameTable<LabelField>& label_field_names();
ViewMode view_mode_from_string(const std::string& s);

struct PointStyle {
  bool show = true;
  PointColoring color_by = PointColoring::Height;
  /// Greys: no track colouring uses it, so a colour on a point means "inside that track".
  std::string colormap = "greys";
  double height_min_m = -0.3;   ///< colour range of height above the ground plane
  double height_max_m = 2.5;
  std::optional<double> intensity_max;  ///< unset: 1 or 255, guessed once per sequence
  double range_max_m = 60;      ///< colour range for PointColoring::Range
  Rgb solid{190, 190, 190};
  float size_px = 1.5f;
  double voxel_m = 0;           ///< voxel-grid downsampling leaf, 0 = off
  double min_range_m = 0;       ///< crop: horizontal range kept
  double max_range_m = 120;
  bool tint_in_boxes = true;    ///< points inside a shown track take its colour
  double tint_strength = 0.85;  ///< 0 = no tint, 1 = the track colour
};

struct TrackStyle {
  bool show = true;
  TrackSelection which = TrackSelection::All;
  TrackColoring color_by = TrackColoring::Confidence;
  std::string colormap = "viridis";
  float line_width_px = 2.5f;
  double low_dash_m = 0.5;     ///< low-confidence outlines dashed with this dash length (0 = solid)
  bool heading = true;          ///< a line from the centre through the front face
  LabelSelection labels = LabelSelection::High;  ///< labelled tracks, placed beside their boxes
  std::vector<LabelField> label_fields{LabelField::Id, LabelField::Class, LabelField::Confidence};  ///< in this order
  bool label_short = false;     ///< class in 3 letters, no units: for small panels
  int label_font_px = 13;
  int trail_frames = 30;        ///< past positions drawn (0 = no trail)
  float trail_width_px = 1.5f;
};

struct PredictionStyle {
  bool show = true;
  std::vector<double> sigmas{1, 2, 3};  ///< ellipses at these Mahalanobis distances
  float line_width_px = 1.5f;
  double fade_per_sigma = 0.3;  ///< each further ellipse mixes this much more background in
  bool line_to_prediction = true;
};

struct OutlineStyle {
  bool show = true;
  Rgb color;
  float line_width_px = 1.0f;
};

struct GridStyle {
  bool show = true;
  double spacing_m = 10;
  double extent_m = 100;        ///< grid drawn within this distance of the view centre
  Rgb color{46, 46, 58};
  double ring_spacing_m = 10;   ///< range rings around the ego, 0 = none
  double ring_max_m = 50;
  Rgb ring_color{70, 70, 88};
  bool ring_labels = true;
};

struct EgoStyle {
  bool show = true;
  double length_m = 4.5, width_m = 1.9, height_m = 1.5;
  double offset_x_m = -1.2;     ///< car centre relative to the sensor origin, along x
  Rgb color{235, 235, 240};
  /// Of the roof fill. Below 1 the frame goes through VTK's order-independent translucency
  /// pass in every view (about 35 ms more per real 1280x720 frame here: bench/render_speed.sh).
  double opacity = 1.0;
};

struct BevStyle {
  double half_height_m = 35;    ///< half of the visible height, metres
  double ahead_m = 18;          ///< view centre this far ahead of the ego
  bool rotate_with_ego = true;  ///< ego forward points up in the image
};

struct ChaseStyle {
  double behind_m = 14;
  double above_m = 10;
  double look_ahead_m = 16;
  double view_angle_deg = 55;
};

struct CameraStyle {
  CameraFollow follow = CameraFollow::Smooth;
  double smoothing_s = 0.6;     ///< time constant of the follow filter, seconds
};

struct HudStyle {
  bool show = true;
  int font_px = 15;
  Rgb color{235, 235, 235};
  bool color_bar = true;
  bool legend = true;
};

struct EncodeStyle {
  int png_compression = 1;      ///< libdeflate level 0..12; 1: ~5 ms per 720p frame, 6: ~2x that, 15% smaller
  std::string video_codec = "libx264";
  std::string video_preset = "superfast";  // x264: ~10% faster per frame than veryfast here, 40% larger files
  int video_crf = 20;
};

struct Style {
  ViewMode view = ViewMode::Both;
  Rgb background{18, 18, 24};
  std::optional<double> ground_z_m;  ///< unset: estimated once per sequence
  /// Set: every *_px size is in points (1/72 inch) at this many pixels per inch, so a
  /// figure looks the same at any resolution. Unset: sizes are pixels of a 720-pixel-high
  /// frame, scaled with the frame height.
  std::optional<double> dpi;
  PointStyle points;
  TrackStyle tracks;
  PredictionStyle prediction;
  OutlineStyle detections{true, {150, 150, 150}, 1.0f};
  OutlineStyle ground_truth{true, {255, 96, 64}, 1.5f};
  GridStyle grid;
  EgoStyle ego;
  BevStyle bev;
  ChaseStyle chase;
  CameraStyle camera;
  HudStyle hud;
  EncodeStyle encode;
};

/// Reads a style file over the defaults. Unknown keys, wrong types and out-of-range
/// values throw mot3d::io::ParseError naming the file, line and key.
Style load_style(const std::string& path);
/// Same, from YAML text (`name` is used in error messages).
Style parse_style(const std::string& yaml_text, const std::string& name);

}  // namespace mot3d::viewer
