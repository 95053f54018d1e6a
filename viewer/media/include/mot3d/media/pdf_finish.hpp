// The last step of every PDF the viewer writes. VTK 9.1's GL2PS exporter makes a page of
// W x H points for a W x H-pixel window, leaves its raster background uncompressed (as
// Debian builds GL2PS) and names the base-14 fonts without embedding them. finish_pdf()
// rewrites the file with qpdf: page at its physical size, streams compressed, the fonts
// replaced by the metric-compatible URW fonts of Debian's fonts-urw-base35, embedded.
#pragma once

#include <string>

namespace mot3d::viewer {

struct PdfFinish {
  /// The page's physical size; 0: keep GL2PS's size (one point per pixel).
  double page_width_points = 0, page_height_points = 0;
  /// Where fonts-urw-base35 puts its OpenType programs (.otf) and metrics (.afm).
  std::string otf_dir = "/usr/share/fonts/opentype/urw-base35";
  std::string afm_dir = "/usr/share/fonts/type1/urw-base35";
};

/// Reads the PDF `in_path` and writes the finished file to `out_path` (which must differ;
/// the caller renames it into place). Throws std::runtime_error naming the file, or the
/// font file that is missing.
void finish_pdf(const std::string& in_path, const std::string& out_path, const PdfFinish& options);

/// W x H pixels printed at `dpi` pixels per inch: W x 72 / dpi points.
inline double pixels_to_points(double pixels, double dpi) { return pixels * 72.0 / dpi; }

}  // namespace mot3d::viewer
