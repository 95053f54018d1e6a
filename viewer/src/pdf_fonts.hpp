// Embedding of the base-14 fonts that GL2PS names (Helvetica, Times, Courier families) as
// the metric-compatible URW fonts of Debian's fonts-urw-base35 (their OpenType CFF files).
#pragma once

#include <string>

class QPDF;

namespace mot3d::viewer::detail {

/// Every non-embedded base-14 Latin Type 1 font of `pdf` gets its URW program (one copy
/// per font file, needs PDF 1.6), a font descriptor and widths from the .afm. Throws
/// std::runtime_error naming a missing or unreadable font file.
void embed_base14_fonts(QPDF& pdf, const std::string& otf_dir, const std::string& afm_dir);

}  // namespace mot3d::viewer::detail
