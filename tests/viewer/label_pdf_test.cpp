// The word boxes of a written PDF, read back with poppler's `pdftotext -bbox-layout`:
// a crowded frame, laid out, has no two words that overlap (more than 15 % of the smaller
// box) and none cut by the page edge, at a video size and at a small size.
#include "dense_scene.hpp"
#include "vector_test_util.hpp"

#include "mot3d/scene/label_layout.hpp"
#include "mot3d/viewer/renderer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <unistd.h>

namespace mot3d::viewer {
namespace {

namespace fs = std::filesystem;

struct Word {
  double x0, y0, x1, y1;
  std::string text;
};

std::vector<Word> pdf_words(const std::string& pdf, double& page_w, double& page_h) {
  const std::string html = test::run_capture("pdftotext -bbox-layout '" + pdf + "' - 2>/dev/null");
  std::smatch m;
  if (std::regex_search(html, m, std::regex(R"re(<page width="([0-9.]+)" height="([0-9.]+)")re")))
    page_w = std::stod(m[1]), page_h = std::stod(m[2]);
  std::vector<Word> out;
  const std::regex word(R"re(<word xMin="([0-9.]+)" yMin="([0-9.]+)" xMax="([0-9.]+)" yMax="([0-9.]+)">([^<]*)</word>)re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), word); it != std::sregex_iterator(); ++it)
    out.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]), std::stod((*it)[4]), (*it)[5]});
  return out;
}

double overlap_of_smaller(const Word& a, const Word& b) {
  const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0), h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  if (w <= 0 || h <= 0) return 0;
  const double smaller = std::min((a.x1 - a.x0) * (a.y1 - a.y0), (b.x1 - b.x0) * (b.y1 - b.y0));
  return smaller > 0 ? w * h / smaller : 0;
}

// Overlapping word pairs and words outside the page.
std::pair<int, int> crowding(const std::string& pdf, std::size_t* words = nullptr) {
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

TEST(LabelPdf, CrowdedFrameHasNoOverlappingWords) {
  MOT3D_REQUIRE_POPPLER();
  const std::string dir = (fs::temp_directory_path() / ("mot3d_label_pdf_" + std::to_string(::getpid()))).string();
  fs::create_directories(dir);
  const FrameInput in = test::dense_frame(150);
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{800, 450}}) {
    Style style = test::dense_style();
    TrailBook trails(style.tracks.trail_frames);
    trails.update(in, style);
    FrameDrawing laid = build_frame(in, trails, in.ego, -1.65, style, w, h);
    FrameDrawing raw = laid;  // the same frame with every label at its anchor
    LabelLayout().layout(laid);
    Renderer r(w, h);
    VectorOptions o;
    const std::string a = dir + "/laid_" + std::to_string(w) + ".pdf", b = dir + "/raw_" + std::to_string(w) + ".pdf";
    r.draw(laid);
    r.export_vector(a, VectorFormat::Pdf, o);
    r.draw(raw);
    r.export_vector(b, VectorFormat::Pdf, o);
    std::size_t words = 0;
    const auto [overlaps, cut] = crowding(a, &words);
    EXPECT_GT(words, 60u) << w << "x" << h << ": the labels are in the PDF as text";
    EXPECT_EQ(overlaps, 0) << w << "x" << h;
    EXPECT_EQ(cut, 0) << w << "x" << h;
    EXPECT_GT(crowding(b).first, 10) << "without the layout the same frame overlaps (the check can fail)";
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mot3d::viewer
