// YAML style files with io's strict YAML reader: every key optional, unknown keys
// rejected, each error naming file, line and key.
#include "mot3d/scene/style.hpp"

#include "mot3d/io/errors.hpp"
#include "mot3d/io/yaml_reader.hpp"
#include "mot3d/names.hpp"
#include "mot3d/scene/colormap.hpp"

#include "mot3d/io/input_file.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/strings.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace mot3d::viewer {

const NameTable<ViewMode>& view_mode_names() {
  static const NameTable<ViewMode> t{{"bev", ViewMode::Bev}, {"chase", ViewMode::Chase}, {"both", ViewMode::Both}};
  return t;
}

const NameTable<TrackColoring>& track_coloring_names() {
  static const NameTable<TrackColoring> t{{"confidence", TrackColoring::Confidence},
                                          {"identity", TrackColoring::Id},
                                          {"id", TrackColoring::Id},
                                          {"class", TrackColoring::Class}};
  return t;
}

const NameTable<LabelField>& label_field_names() {
  static const NameTable<LabelField> t{{"id", LabelField::Id}, {"class", LabelField::Class},
                                       {"confidence", LabelField::Confidence}, {"speed", LabelField::Speed}};
  return t;
}

ViewMode view_mode_from_string(const std::string& s) {
  if (const auto v = parse_name(view_mode_names(), s)) return *v;
  throw std::invalid_argument("view must be " + joined_names(view_mode_names()) + ", not " + quoted_value(s));
}

namespace {

using io::YamlReader;

float size(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  return static_cast<float>(r.number(n, key, 0.1, 64));
}

Rgb color(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() != 3) r.fail(n, key, "expected [r, g, b] with components 0..255");
  return {static_cast<std::uint8_t>(r.integer(n[0], key, 0, 255)), static_cast<std::uint8_t>(r.integer(n[1], key, 0, 255)),
          static_cast<std::uint8_t>(r.integer(n[2], key, 0, 255))};
}

// A number, or "auto" for unset.
std::optional<double> number_or_auto(const YamlReader& r, const YAML::Node& n, const std::string& key, double lo, double hi) {
  if (n.IsScalar() && n.Scalar() == "auto") return std::nullopt;
  return r.number(n, key, lo, hi);
}

void read_style(const YAML::Node& root, const YamlReader& r, Style& s) {
  auto outline = [&r](OutlineStyle& o) {
    return [&r, &o](const YAML::Node& n, const std::string& p) {
      r.section(n, p, {{"show", [&](auto& v, auto& k) { o.show = r.boolean(v, k); }},
                       {"color", [&](auto& v, auto& k) { o.color = color(r, v, k); }},
                       {"line_width_px", [&](auto& v, auto& k) { o.line_width_px = size(r, v, k); }}});
    };
  };
  auto colormap = [&r](const YAML::Node& v, const std::string& k) {
    const std::string name = r.text(v, k);
    try {
      Colormap::get(name);
    } catch (const std::invalid_argument& e) {
      r.fail(v, k, e.what());
    }
    return name;
  };
  auto& P = s.points;
  auto& T = s.tracks;
  auto& Q = s.prediction;
  auto& G = s.grid;
  auto& E = s.ego;
  r.section(root, "", {
    {"view", [&](auto& v, auto& k) { s.view = r.choice(v, k, view_mode_names()); }},
    {"dpi", [&](auto& v, auto& k) { s.dpi = number_or_auto(r, v, k, 10, 2400); }},
    {"background", [&](auto& v, auto& k) { s.background = color(r, v, k); }},
    {"ground_z_m", [&](auto& v, auto& k) { s.ground_z_m = number_or_auto(r, v, k, -100, 100); }},
    {"points", [&](auto& n, auto& p) { r.section(n, p, {
      {"show", [&](auto& v, auto& k) { P.show = r.boolean(v, k); }},
      {"color_by", [&](auto& v, auto& k) { P.color_by = r.choice<PointColoring>(v, k, {{"height", PointColoring::Height}, {"intensity", PointColoring::Intensity}, {"range", PointColoring::Range}, {"solid", PointColoring::Solid}}); }},
      {"colormap", [&](auto& v, auto& k) { P.colormap = colormap(v, k); }},
      {"height_min_m", [&](auto& v, auto& k) { P.height_min_m = r.number(v, k, -50, 50); }},
      {"height_max_m", [&](auto& v, auto& k) { P.height_max_m = r.number(v, k, -50, 50); }},
      {"intensity_max", [&](auto& v, auto& k) { P.intensity_max = number_or_auto(r, v, k, 1e-6, 1e9); }},
      {"range_max_m", [&](auto& v, auto& k) { P.range_max_m = r.number(v, k, 0.1, 1e4); }},
      {"solid_color", [&](auto& v, auto& k) { P.solid = color(r, v, k); }},
      {"size_px", [&](auto& v, auto& k) { P.size_px = size(r, v, k); }},
      {"voxel_m", [&](auto& v, auto& k) { P.voxel_m = r.number(v, k, 0, 10); }},
      {"min_range_m", [&](auto& v, auto& k) { P.min_range_m = r.number(v, k, 0, 1e4); }},
      {"max_range_m", [&](auto& v, auto& k) { P.max_range_m = r.number(v, k, 0, 1e4); }},
      {"tint_in_boxes", [&](auto& v, auto& k) { P.tint_in_boxes = r.boolean(v, k); }},
      {"tint_strength", [&](auto& v, auto& k) { P.tint_strength = r.number(v, k, 0, 1); }}}); }},
    {"tracks", [&](auto& n, auto& p) { r.section(n, p, {
      {"show", [&](auto& v, auto& k) { T.show = r.boolean(v, k); }},
      {"which", [&](auto& v, auto& k) { T.which = r.choice<TrackSelection>(v, k, {{"all", TrackSelection::All}, {"reported", TrackSelection::Reported}}); }},
      {"color_by", [&](auto& v, auto& k) { T.color_by = r.choice<TrackColoring>(v, k, track_coloring_names()); }},
      {"colormap", [&](auto& v, auto& k) { T.colormap = colormap(v, k); }},
      {"line_width_px", [&](auto& v, auto& k) { T.line_width_px = size(r, v, k); }},
      {"low_dash_m", [&](auto& v, auto& k) { T.low_dash_m = r.number(v, k, 0, 10); }},
      {"heading", [&](auto& v, auto& k) { T.heading = r.boolean(v, k); }},
      {"labels", [&](auto& v, auto& k) { T.labels = r.choice<LabelSelection>(v, k, {{"none", LabelSelection::None}, {"high", LabelSelection::High}, {"all", LabelSelection::All}}); }},
      {"label_font_px", [&](auto& v, auto& k) { T.label_font_px = r.integer(v, k, 4, 200); }},
      {"label_short", [&](auto& v, auto& k) { T.label_short = r.boolean(v, k); }},
      {"label_fields", [&](auto& v, auto& k) {
         if (!v.IsSequence() || v.size() == 0 || v.size() > 4) r.fail(v, k, "expected a list of 1 to 4 of " + joined_names(label_field_names()));
         T.label_fields.clear();
         for (std::size_t i = 0; i < v.size(); ++i) T.label_fields.push_back(r.choice<LabelField>(v[i], k, label_field_names()));
       }},
      {"trail_frames", [&](auto& v, auto& k) { T.trail_frames = r.integer(v, k, 0, 100000); }},
      {"trail_width_px", [&](auto& v, auto& k) { T.trail_width_px = size(r, v, k); }}}); }},
    {"prediction", [&](auto& n, auto& p) { r.section(n, p, {
      {"show", [&](auto& v, auto& k) { Q.show = r.boolean(v, k); }},
      {"sigmas", [&](auto& v, auto& k) {
        if (!v.IsSequence()) r.fail(v, k, "expected a list such as [1, 2, 3]");
        Q.sigmas.clear();
        for (const auto& e : v) Q.sigmas.push_back(r.number(e, k, 0.01, 10));
      }},
      {"line_width_px", [&](auto& v, auto& k) { Q.line_width_px = size(r, v, k); }},
      {"fade_per_sigma", [&](auto& v, auto& k) { Q.fade_per_sigma = r.number(v, k, 0, 1); }},
      {"line_to_prediction", [&](auto& v, auto& k) { Q.line_to_prediction = r.boolean(v, k); }}}); }},
    {"detections", outline(s.detections)},
    {"ground_truth", outline(s.ground_truth)},
    {"grid", [&](auto& n, auto& p) { r.section(n, p, {
      {"show", [&](auto& v, auto& k) { G.show = r.boolean(v, k); }},
      {"spacing_m", [&](auto& v, auto& k) { G.spacing_m = r.number(v, k, 0.1, 1e4); }},
      {"extent_m", [&](auto& v, auto& k) { G.extent_m = r.number(v, k, 0, 1e5); }},
      {"color", [&](auto& v, auto& k) { G.color = color(r, v, k); }},
      {"ring_spacing_m", [&](auto& v, auto& k) { G.ring_spacing_m = r.number(v, k, 0, 1e4); }},
      {"ring_max_m", [&](auto& v, auto& k) { G.ring_max_m = r.number(v, k, 0, 1e5); }},
      {"ring_color", [&](auto& v, auto& k) { G.ring_color = color(r, v, k); }},
      {"ring_labels", [&](auto& v, auto& k) { G.ring_labels = r.boolean(v, k); }}}); }},
    {"ego", [&](auto& n, auto& p) { r.section(n, p, {
      {"show", [&](auto& v, auto& k) { E.show = r.boolean(v, k); }},
      {"length_m", [&](auto& v, auto& k) { E.length_m = r.number(v, k, 0, 100); }},
      {"width_m", [&](auto& v, auto& k) { E.width_m = r.number(v, k, 0, 100); }},
      {"height_m", [&](auto& v, auto& k) { E.height_m = r.number(v, k, 0, 100); }},
      {"offset_x_m", [&](auto& v, auto& k) { E.offset_x_m = r.number(v, k, -100, 100); }},
      {"color", [&](auto& v, auto& k) { E.color = color(r, v, k); }},
      {"opacity", [&](auto& v, auto& k) { E.opacity = r.number(v, k, 0, 1); }}}); }},
    {"bev", [&](auto& n, auto& p) { r.section(n, p, {
      {"half_height_m", [&](auto& v, auto& k) { s.bev.half_height_m = r.number(v, k, 0.1, 1e5); }},
      {"ahead_m", [&](auto& v, auto& k) { s.bev.ahead_m = r.number(v, k, -1e5, 1e5); }},
      {"rotate_with_ego", [&](auto& v, auto& k) { s.bev.rotate_with_ego = r.boolean(v, k); }}}); }},
    {"chase", [&](auto& n, auto& p) { r.section(n, p, {
      {"behind_m", [&](auto& v, auto& k) { s.chase.behind_m = r.number(v, k, 0, 1e4); }},
      {"above_m", [&](auto& v, auto& k) { s.chase.above_m = r.number(v, k, 0.1, 1e4); }},
      {"look_ahead_m", [&](auto& v, auto& k) { s.chase.look_ahead_m = r.number(v, k, -1e4, 1e4); }},
      {"view_angle_deg", [&](auto& v, auto& k) { s.chase.view_angle_deg = r.number(v, k, 5, 170); }}}); }},
    {"camera", [&](auto& n, auto& p) { r.section(n, p, {
      {"follow", [&](auto& v, auto& k) { s.camera.follow = r.choice<CameraFollow>(v, k, {{"fixed", CameraFollow::Fixed}, {"smooth", CameraFollow::Smooth}}); }},
      {"smoothing_s", [&](auto& v, auto& k) { s.camera.smoothing_s = r.number(v, k, 0, 1e3); }}}); }},
    {"hud", [&](auto& n, auto& p) { r.section(n, p, {
      {"show", [&](auto& v, auto& k) { s.hud.show = r.boolean(v, k); }},
      {"font_px", [&](auto& v, auto& k) { s.hud.font_px = r.integer(v, k, 4, 400); }},
      {"color", [&](auto& v, auto& k) { s.hud.color = color(r, v, k); }},
      {"color_bar", [&](auto& v, auto& k) { s.hud.color_bar = r.boolean(v, k); }},
      {"legend", [&](auto& v, auto& k) { s.hud.legend = r.boolean(v, k); }}}); }},
    {"encode", [&](auto& n, auto& p) { r.section(n, p, {
      {"png_compression", [&](auto& v, auto& k) { s.encode.png_compression = r.integer(v, k, 0, 12); }},
      {"video_codec", [&](auto& v, auto& k) { s.encode.video_codec = r.text(v, k); }},
      {"video_preset", [&](auto& v, auto& k) { s.encode.video_preset = r.text(v, k); }},
      {"video_crf", [&](auto& v, auto& k) { s.encode.video_crf = r.integer(v, k, 0, 51); }}}); }},
  });
  if (P.height_max_m <= P.height_min_m) r.fail_file("points.height_max_m must be greater than points.height_min_m");
}

}  // namespace

Style parse_style(const std::string& yaml_text, const std::string& name) {
  Style s;
  const YamlReader r(yaml_text, name);
  if (r.root().IsNull()) return s;  // an empty file keeps every default
  read_style(r.root(), r, s);
  return s;
}

Style load_style(const std::string& path) {
  return parse_style(io::read_input_file(path, io::limits::kMaxTextFileBytes), path);
}

}  // namespace mot3d::viewer
