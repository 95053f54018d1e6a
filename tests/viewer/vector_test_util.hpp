// Reading vector outputs back with independent tools: poppler (pdfinfo, pdftotext,
// pdftoppm) for PDF, xmllint for SVG. Tests skip with a message when they are missing.
#pragma once

#include "media_util.hpp"
#include "run_binary.hpp"
#include "shared_data.hpp"

#include "mot3d/viewer/image.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <string>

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

/// Page 1 rasterised by pdftoppm at 72 DPI (one pixel per point: the window's pixels).
inline viewer::Image pdf_page_pixels(const std::string& pdf) {
  const std::string ppm = run_capture("pdftoppm -r 72 -f 1 -l 1 '" + pdf + "' 2>/dev/null");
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
