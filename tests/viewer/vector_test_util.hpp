// Reading vector outputs back with independent tools: poppler (pdfinfo, pdftotext,
// pdftoppm, pdffonts) for PDF, xmllint for SVG. Tests skip with a message when they are missing.
#pragma once

#include "media_util.hpp"
#include "run_binary.hpp"
#include "shared_data.hpp"

#include "mot3d/scene/image.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace mot3d::test {

#define MOT3D_REQUIRE_POPPLER()                                                                          \
  do {                                                                                                   \
    if (!::mot3d::test::have_program("pdftotext") || !::mot3d::test::have_program("pdftoppm"))           \
      GTEST_SKIP() << "pdftotext/pdftoppm not on PATH (Debian package poppler-utils, scripts/install-deps.sh)"; \
  } while (0)

inline int pdf_pages(const std::string& pdf) {
  const std::string info = run_capture("pdfinfo '" + pdf + "' 2>&1");
  std::smatch m;
  return std::regex_search(info, m, std::regex("Pages:\\s+(\\d+)")) ? std::stoi(m[1]) : -1;
}

/// pdftotext's text, and whether poppler complained about the file (stderr not empty).
inline std::string pdf_text(const std::string& pdf, bool* clean = nullptr) {
  const std::string err = run_capture("pdftotext '" + pdf + "' /dev/null 2>&1");
  if (clean) *clean = err.empty();
  return run_capture("pdftotext '" + pdf + "' - 2>/dev/null");
}

/// Page 1's size in points as pdfinfo reports it ({-1, -1} if unreadable).
inline std::pair<double, double> pdf_page_size_points(const std::string& pdf) {
  const std::string info = run_capture("pdfinfo '" + pdf + "' 2>&1");
  std::smatch m;
  if (!std::regex_search(info, m, std::regex("Page size:\\s+([0-9.]+) x ([0-9.]+) pts"))) return {-1, -1};
  return {std::stod(m[1]), std::stod(m[2])};
}

/// The fonts pdffonts lists, and how many of them are not embedded ("emb" column "no").
struct PdfFonts {
  int fonts = 0, not_embedded = 0;
  std::string listing;
};
inline PdfFonts pdf_fonts(const std::string& pdf) {
  PdfFonts f;
  f.listing = run_capture("pdffonts '" + pdf + "' 2>&1");
  std::istringstream in(f.listing);
  std::string line;
  bool table = false;
  while (std::getline(in, line)) {
    if (line.rfind("----", 0) == 0) { table = true; continue; }
    if (!table || line.empty()) continue;
    // name type encoding emb sub uni object ID: "emb" is the 5th field from the end.
    std::vector<std::string> t;
    std::istringstream w(line);
    for (std::string x; w >> x;) t.push_back(x);
    if (t.size() < 6) continue;
    ++f.fonts;
    f.not_embedded += t[t.size() - 5] != "yes";
  }
  return f;
}

/// Page 1 rasterised by pdftoppm at `dpi` (72: one pixel per point).
inline viewer::Image pdf_page_pixels(const std::string& pdf, double dpi = 72) {
  const std::string ppm = run_capture("pdftoppm -r " + std::to_string(dpi) + " -f 1 -l 1 '" + pdf + "' 2>/dev/null");
  viewer::Image img;
  int w = 0, h = 0, maxv = 0, used = 0;
  if (std::sscanf(ppm.c_str(), "P6 %d %d %d%n", &w, &h, &maxv, &used) != 3 || maxv != 255) return img;
  const std::size_t start = static_cast<std::size_t>(used) + 1;
  if (ppm.size() < start + static_cast<std::size_t>(w) * h * 3) return img;
  img.width = w;
  img.height = h;
  img.rgb.assign(ppm.begin() + static_cast<std::ptrdiff_t>(start),
                 ppm.begin() + static_cast<std::ptrdiff_t>(start + static_cast<std::size_t>(w) * h * 3));
  return img;
}

/// Whether xmllint parses the file as well-formed XML.
inline bool xml_well_formed(const std::string& path) {
  return run_shell("xmllint --noout '" + path + "'") == 0;
}

}  // namespace mot3d::test
