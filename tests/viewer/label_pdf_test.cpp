// The word boxes of a written PDF, read back with poppler's `pdftotext -bbox-layout`:
// a crowded frame, laid out, has no two words that overlap (more than 15 % of the smaller
// box) and none cut by the page edge, at a video size and at a small size.
#include "dense_scene.hpp"
#include "vector_test_util.hpp"

#include "mot3d/scene/label_layout.hpp"
#include "mot3d/viewer/renderer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

namespace mot3d::viewer {
namespace {

namespace fs = std::filesystem;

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
    const auto [overlaps, cut] = test::pdf_word_crowding(a, &words);
    EXPECT_GT(words, 60u) << w << "x" << h << ": the labels are in the PDF as text";
    EXPECT_EQ(overlaps, 0) << w << "x" << h;
    EXPECT_EQ(cut, 0) << w << "x" << h;
    EXPECT_GT(test::pdf_word_crowding(b).first, 10) << "without the layout the same frame overlaps (the check can fail)";
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mot3d::viewer
