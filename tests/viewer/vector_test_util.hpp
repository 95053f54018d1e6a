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

struct PdfWord {
  double x0, y0, x1, y1;
  std::string text;
};

inline std::vector<PdfWord> pdf_words(const std::string& pdf, double& page_w, double& page_h) {
  const std::string html = run_capture("pdftotext -bbox-layout '" + pdf + "' - 2>/dev/null");
  std::smatch m;
  if (std::regex_search(html, m, std::regex(R"re(<page width="([0-9.]+)" height="([0-9.]+)")re")))
    page_w = std::stod(m[1]), page_h = std::stod(m[2]);
  std::vector<PdfWord> out;
  const std::regex word(R"re(<word xMin="([0-9.]+)" yMin="([0-9.]+)" xMax="([0-9.]+)" yMax="([0-9.]+)">([^<]*)</word>)re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), word); it != std::sregex_iterator(); ++it)
    out.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]), std::stod((*it)[4]), (*it)[5]});
  return out;
}

inline double overlap_of_smaller(const PdfWord& a, const PdfWord& b) {
  const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0), h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  if (w <= 0 || h <= 0) return 0;
  const double smaller = std::min((a.x1 - a.x0) * (a.y1 - a.y0), (b.x1 - b.x0) * (b.y1 - b.y0));
  return smaller > 0 ? w * h / smaller : 0;
}

/// Word boxes of a PDF (pdftotext -bbox-layout): pairs that overlap by more than 15 % of the
/// smaller box, and words outside the page.
inline std::pair<int, int> pdf_word_crowding(const std::string& pdf, std::size_t* words = nullptr) {
  double W = 0, H = 0;
  const auto ws = pdf_words(pdf, W, H);
  if (words) *words = ws.size();
  int overlaps = 0, cut = 0;
  for (std::size_t i = 0; i < ws.size(); ++i) {
    if (ws[i].x0 < -0.5 || ws[i].y0 < -0.5 || ws[i].x1 > W + 0.5 || ws[i].y1 > H + 0.5) ++cut;
    for (std::size_t j = i + 1; j < ws.size(); ++j) overlaps += overlap_of_smaller(ws[i], ws[j]) > 0.15;
  }
  return {overlaps, cut};
}

}  // namespace mot3d::test
