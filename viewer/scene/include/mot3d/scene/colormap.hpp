// Colour lookup tables. The tables themselves live in assets/colormaps/*.csv (256 rows of
// r,g,b) and are compiled in by viewer/CMakeLists.txt, so the binary needs no data files.
#pragma once

#include "mot3d/scene/image.hpp"

#include <array>
#include "mot3d/types.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace mot3d::viewer {

class Colormap {
 public:
  /// Throws std::invalid_argument listing the known names for an unknown one.
  static const Colormap& get(const std::string& name);
  static std::vector<std::string> names();

  const std::string& name() const { return name_; }
  /// t in [0, 1] (clamped; NaN gives the lowest colour), nearest of the 256 entries.
  Rgb at(double t) const;
  const std::array<Rgb, 256>& table() const { return lut_; }

  Colormap(std::string name, const std::array<Rgb, 256>& lut) : name_(std::move(name)), lut_(lut) {}

 private:
  std::string name_;
  std::array<Rgb, 256> lut_;
};

/// The palette entry of a track ID: Glasbey (maximally distinct neighbours), dark entries
/// lightened for dark backgrounds; IDs wrap every 256.
Rgb id_color(std::int64_t id);

/// CIE76 colour difference of two sRGB colours in CIELAB (D65): about 2.3 is just
/// noticeable, 20 and more reads as a different colour at a glance.
double delta_e(Rgb a, Rgb b);

/// Identity colours of one sequence. An ID keeps the colour it gets when first seen for as
/// long as it shows up (the same in every run: the assignment depends only on the frames);
/// an ID unseen for forget_frames() is forgotten, so memory follows the live tracks.
/// A new ID takes its palette entry id_color(id) unless that is closer than
/// kMinDeltaE to the colour of an ID alive (seen in the last `alive_frames` frames) or to
/// one of the `reserved` colours (ground truth, detections, background); then it takes
/// the palette entry farthest from all of those. Measured (tests/scene): up to 50 tracks
/// alive together differ by at least kMinDeltaE, 150 by at least 14.5.
class IdentityColors {
 public:
  static constexpr double kMinDeltaE = 20;
  explicit IdentityColors(int alive_frames = 30) : alive_frames_(alive_frames < 1 ? 1 : alive_frames) {}
  /// The IDs shown at `frame`; frames in increasing order.
  void update(std::int64_t frame, const std::vector<std::int64_t>& ids, const std::vector<Rgb>& reserved = {});
  /// The colour given to `id`; an ID never seen (or forgotten): id_color(id).
  Rgb of(std::int64_t id) const;
  std::int64_t forget_frames() const { return 10 * static_cast<std::int64_t>(alive_frames_); }
  std::size_t remembered() const { return ids_.size(); }

 private:
  int alive_frames_;
  struct Entry {
    std::size_t index = 0;  ///< palette entry: id_color(index)
    std::int64_t last_frame = 0;
  };
  std::map<std::int64_t, Entry> ids_;  // IDs seen in the last forget_frames()
};

/// Colour-blind-safe class colours (Okabe & Ito): Car sky blue, Pedestrian vermillion,
/// Cyclist bluish green, other classes reddish purple.
Rgb class_color(Category c);

}  // namespace mot3d::viewer
