// Vector output through VTK's GL2PS exporter, rendered headless (DISPLAY unset): each
// format is checked with an independent reader (poppler, xmllint), and the PDF page,
// rasterised by pdftoppm, is compared with the PNG pixels of the same view.
#include "test_scenes.hpp"
#include "vector_test_util.hpp"

#include "mot3d/scene/colormap.hpp"
#include "mot3d/viewer/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <sstream>
#include <unistd.h>

namespace mot3d::viewer {
namespace {

namespace fs = std::filesystem;
using test::bare_style;
using test::make_track;

// Both views, HUD, legend, colour bar, labels, ellipses, points: the full default style.
FrameInput full_scene(std::size_t points = 3000) {
  FrameInput in;
  in.frame = 3;
  in.time = 0.3;
  for (int i = 0; i < 6; ++i) {
    TrackReport t = make_track(10 + i, 6.0 + 4 * i, -6.0 + 2.5 * i, 4.0, 1.8, 0.15 * i + 0.1, i % 2 == 0);
    t.box.z = -0.25;
    t.predicted_cov_xy << 0.5, 0.1, 0.1, 0.3;
    in.tracks.push_back(t);
  }
  Detection d;
  d.box = {10, 3, -0.25, 4, 1.8, 1.5, 0.3};
  in.detections.push_back(d);
  auto cloud = std::make_shared<pointcloud::PointCloud>();
  for (std::size_t i = 0; i < points; ++i) {
    const double a = 0.002 * static_cast<double>(i), r = 4 + static_cast<double>(i % 40);
    cloud->push_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)), -1.0f, 0.5f);
  }
  in.points = cloud;
  return in;
}

FrameDrawing full_drawing(const FrameInput& in, int w, int h) {
  Style s;
  s.ground_z_m = -1.0;
  TrailBook trails(s.tracks.trail_frames);
  trails.update(in, s);
  return build_frame(in, trails, in.ego, -1.0, s, w, h);
}

Renderer& renderer() {
  static Renderer r(320, 180);
  return r;
}

std::string out_dir(const std::string& name) {
  const std::string d = test::temp_dir("vector_" + name);
  fs::create_directories(d);
  return d;
}

TEST(VectorExport, PdfParsesWithOnePageAndTheLabels) {
  MOT3D_REQUIRE_POPPLER();
  const std::string pdf = out_dir("pdf") + "/frame.pdf";
  renderer().draw(full_drawing(full_scene(), 640, 360));
  renderer().export_vector(pdf, VectorFormat::Pdf, {});
  EXPECT_EQ(test::pdf_pages(pdf), 1);
  bool clean = false;
  const std::string text = test::pdf_text(pdf, &clean);
  EXPECT_TRUE(clean) << "poppler reported errors in " << pdf;
  for (const char* s : {"10 Car 0.10", "12 Car 0.40", "frame 000003", "bird's-eye view", "chase view", "confidence"})
    EXPECT_NE(text.find(s), std::string::npos) << "missing '" << s << "' in:\n" << text;
  EXPECT_EQ(text.find("11 Car"), std::string::npos) << "low-confidence tracks have no label by default";
  EXPECT_FALSE(fs::exists(pdf + ".tmp." + std::to_string(::getpid()) + ".pdf")) << "temporary left behind";
  EXPECT_FALSE(fs::exists(pdf + ".tmp." + std::to_string(::getpid()))) << "finished temporary left behind";
}

TEST(VectorExport, SvgIsXmlWithTheLabelsAndVectorGeometry) {
  const std::string svg = out_dir("svg") + "/frame.svg";
  renderer().draw(full_drawing(full_scene(), 640, 360));
  renderer().export_vector(svg, VectorFormat::Svg, {});
  if (test::have_program("xmllint")) {
    EXPECT_TRUE(test::xml_well_formed(svg)) << svg;
  }
  const std::string s = test::slurp(svg);
  ASSERT_NE(s.find("<svg"), std::string::npos);
  for (const char* label : {">10 Car 0.10<", ">12 Car 0.40<", ">14 Car 0.70<"})
    EXPECT_NE(s.find(label), std::string::npos) << "missing " << label;
  // Boxes, ellipses, grid and points are primitives (GL2PS writes wide lines as polygons).
  std::size_t prims = 0;
  for (std::size_t at = 0; (at = s.find("<polygon", at)) != std::string::npos; ++at) ++prims;
  for (std::size_t at = 0; (at = s.find("<line", at)) != std::string::npos; ++at) ++prims;
  for (std::size_t at = 0; (at = s.find("<circle", at)) != std::string::npos; ++at) ++prims;
  EXPECT_GT(prims, 1000u) << "geometry missing from the SVG";
}

TEST(VectorExport, EpsHasItsHeaderAndTheLabels) {
  const std::string eps = out_dir("eps") + "/frame.eps";
  renderer().draw(full_drawing(full_scene(), 640, 360));
  renderer().export_vector(eps, VectorFormat::Eps, {});
  const std::string s = test::slurp(eps);
  EXPECT_EQ(s.rfind("%!PS-Adobe-3.0 EPSF-3.0", 0), 0u);
  EXPECT_NE(s.find("%%BoundingBox: 0 0 640 360"), std::string::npos);
  EXPECT_NE(s.find("(10 Car 0.10)"), std::string::npos);
  EXPECT_NE(s.find("%%EOF"), std::string::npos);
}

TEST(VectorExport, EpsTextAsPathsHasNoTextLeft) {
  const std::string eps = out_dir("eps_paths") + "/frame.eps";
  renderer().draw(full_drawing(full_scene(), 640, 360));
  VectorOptions o;
  o.text_as_paths = true;
  renderer().export_vector(eps, VectorFormat::Eps, o);
  const std::string s = test::slurp(eps);
  EXPECT_EQ(s.find("(10 Car 0.10)"), std::string::npos) << "label still a string";
  EXPECT_NE(s.find("Pathified string: 10 Car 0.10"), std::string::npos) << "label not drawn as a path";
}

// The box edge of the old hand-written SVG test, now through GL2PS: front edge of a car at
// x = 5 + 2.05 m spans y = +-1 m, i.e. pixels 90..110 at row 29.5 (10 px per metre).
TEST(VectorExport, SvgBoxEdgeAtTheProjectedPixels) {
  const Style s = bare_style();
  FrameInput in;
  in.tracks.push_back(make_track(1, 5.0, 0.0, 4.1, 2.0, 1.0, true));
  const std::string svg = out_dir("edge") + "/edge.svg";
  renderer().draw(build_frame(in, TrailBook(0), {}, 0, s, 200, 200));
  renderer().export_vector(svg, VectorFormat::Svg, {});
  const std::string text = test::slurp(svg);
  // The colormap's viridis(1.0): the polygons of the confidence-1 box.
  const Rgb c = Colormap::get("viridis").at(1.0);
  char hex[8];
  std::snprintf(hex, sizeof hex, "#%02x%02x%02x", c.r, c.g, c.b);
  const std::regex poly("<polygon fill=\"" + std::string(hex) + "\"[^>]*points=\"([^\"]*)\"");
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), poly); it != std::sregex_iterator(); ++it) {
    std::stringstream pts((*it)[1].str());
    double x, y;
    char comma;
    while (pts >> x >> comma >> y) {
      min_x = std::min(min_x, x), max_x = std::max(max_x, x);
      min_y = std::min(min_y, y), max_y = std::max(max_y, y);
    }
  }
  ASSERT_LT(min_x, 1e8) << "no box polygon in\n" << text.substr(0, 1500);
  // Line width 3 px: +-1.5 px around the edges. Box: x 2.95..7.05 m -> rows 29.5..70.5
  // (GL2PS puts pixel centres half a pixel off: within the tolerance).
  EXPECT_NEAR(min_x, 90 - 1.5, 1.0);
  EXPECT_NEAR(max_x, 110 + 1.5, 1.0);
  EXPECT_NEAR(min_y, 29.5 - 1.5, 1.0);
  EXPECT_NEAR(max_y, 70.5 + 1.5, 1.0);
  EXPECT_NE(text.find("fill=\"#0a141e\""), std::string::npos) << "background (10, 20, 30)";
}

// The PDF page (points rasterised, the rest vectors) rasterised by poppler against the PNG
// pixels of the same draw. Differences, measured on this 640x360 full-style frame: mean
// 10.5 / 255 per channel, 9.0% of pixels off by more than 48. Where they come from: GL2PS
// draws the HUD's translucent text backdrops opaque (it exports without blending), HUD
// lines are not clipped at the view's edge as VTK clips them on screen, text is set in
// Helvetica instead of VTK's own font, and poppler anti-aliases the vector edges.
// Geometry and points coincide. Thresholds: 14 / 255 and 13%; drawn pixels found in the
// other image (within 1 px): measured 80.2% (PNG in PDF) and 81.5% (PDF in PNG) of about
// 24,700 drawn pixels; a blank page would give 0%. Threshold 70%.
constexpr double kMaxMeanDiff = 14.0, kMaxFractionOff = 0.13, kMinDrawnFound = 0.70;

TEST(VectorExport, RasterisedPdfPageMatchesThePng) {
  MOT3D_REQUIRE_POPPLER();
  const std::string pdf = out_dir("compare") + "/frame.pdf";
  renderer().draw(full_drawing(full_scene(), 640, 360));
  const Image png = renderer().read_back();
  // The page at 150 DPI, rasterised at 150 DPI: the scaled page holds the same drawing.
  VectorOptions o;
  o.pdf.page_width_points = pixels_to_points(640, 150);
  o.pdf.page_height_points = pixels_to_points(360, 150);
  renderer().export_vector(pdf, VectorFormat::Pdf, o);
  const Image page = test::pdf_page_pixels(pdf, 150);
  ASSERT_EQ(page.width, png.width);
  ASSERT_EQ(page.height, png.height);
  double sum = 0;
  std::size_t off = 0;
  for (std::size_t i = 0; i < png.rgb.size(); i += 3) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(png.rgb[i + c]) - int(page.rgb[i + c]));
      sum += d;
      worst = std::max(worst, d);
    }
    off += worst > 48;
  }
  const double mean = sum / static_cast<double>(png.rgb.size());
  const double frac = static_cast<double>(off) / (png.rgb.size() / 3.0);
  std::cout << "[ measured ] PDF vs PNG: mean |diff| " << mean << " / 255, " << 100 * frac << "% pixels off by > 48\n";
  EXPECT_LT(mean, kMaxMeanDiff);
  EXPECT_LT(frac, kMaxFractionOff);
  // Most of the frame is background, so a mean over all pixels barely tells a blank page
  // from a right one. Also compared: the drawn pixels (off the background by more than
  // 48) of each image that have a drawn pixel of the other within 1 px.
  const Rgb bg = Style{}.background;
  auto drawn = [&](const Image& im, int x, int y) {
    const Rgb c = im.at(x, y);
    return std::max({std::abs(c.r - bg.r), std::abs(c.g - bg.g), std::abs(c.b - bg.b)}) > 48;
  };
  auto near_drawn = [&](const Image& im, int x, int y) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int u = x + dx, v = y + dy;
        if (u >= 0 && v >= 0 && u < im.width && v < im.height && drawn(im, u, v)) return true;
      }
    return false;
  };
  std::size_t png_drawn = 0, png_matched = 0, pdf_drawn = 0, pdf_matched = 0;
  for (int y = 0; y < png.height; ++y)
    for (int x = 0; x < png.width; ++x) {
      if (drawn(png, x, y)) png_drawn++, png_matched += near_drawn(page, x, y);
      if (drawn(page, x, y)) pdf_drawn++, pdf_matched += near_drawn(png, x, y);
    }
  const double recall = static_cast<double>(png_matched) / std::max<std::size_t>(1, png_drawn);
  const double precision = static_cast<double>(pdf_matched) / std::max<std::size_t>(1, pdf_drawn);
  std::cout << "[ measured ] drawn PNG pixels found in the PDF: " << 100 * recall << "%, drawn PDF pixels found in the PNG: "
            << 100 * precision << "% (" << png_drawn << " / " << pdf_drawn << " drawn)\n";
  EXPECT_GT(png_drawn, 5000u) << "the scene is too empty for this test";
  EXPECT_GT(recall, kMinDrawnFound);
  EXPECT_GT(precision, kMinDrawnFound);
}

// GL2PS's page is 640 x 360 pt with a raw 691 KB background and unembedded fonts; the
// finished one has the printed size, compressed streams and the URW fonts embedded.
TEST(VectorExport, PdfHasThePrintedSizeEmbeddedFontsAndCompressedStreams) {
  MOT3D_REQUIRE_POPPLER();
  if (!test::have_program("pdffonts")) GTEST_SKIP() << "pdffonts not on PATH (poppler-utils)";
  const std::string pdf = out_dir("finish") + "/frame.pdf";
  renderer().draw(full_drawing(full_scene(), 640, 360));
  VectorOptions o;
  o.pdf.page_width_points = pixels_to_points(640, 300);  // 153.6 x 86.4 pt
  o.pdf.page_height_points = pixels_to_points(360, 300);
  renderer().export_vector(pdf, VectorFormat::Pdf, o);
  const auto [w, h] = test::pdf_page_size_points(pdf);
  EXPECT_NEAR(w, 153.6, 0.5);
  EXPECT_NEAR(h, 86.4, 0.5);
  const test::PdfFonts fonts = test::pdf_fonts(pdf);
  EXPECT_GT(fonts.fonts, 0) << fonts.listing;
  EXPECT_EQ(fonts.not_embedded, 0) << fonts.listing;
  EXPECT_NE(fonts.listing.find("NimbusSans-Regular"), std::string::npos) << fonts.listing;
  bool clean = false;
  const std::string text = test::pdf_text(pdf, &clean);
  EXPECT_TRUE(clean) << "poppler reported errors in " << pdf;
  EXPECT_NE(text.find("10 Car 0.10"), std::string::npos) << text;
  // Measured 222,870 bytes (two embedded fonts: 122 KB of it); GL2PS alone wrote 907,008.
  const auto size = fs::file_size(pdf);
  std::cout << "[ measured ] finished 640x360 PDF: " << size << " bytes\n";
  EXPECT_LT(size, 260000u) << pdf;
}

TEST(VectorExport, MissingFontFileIsAnErrorNamingItAndWritesNothing) {
  const std::string pdf = out_dir("nofont") + "/frame.pdf";
  renderer().draw(full_drawing(full_scene(10), 320, 180));
  VectorOptions o;
  o.pdf.otf_dir = "/nonexistent_fonts_mot3d";
  try {
    renderer().export_vector(pdf, VectorFormat::Pdf, o);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_fonts_mot3d/NimbusSans-Regular.otf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(pdf), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(pdf));
  EXPECT_TRUE(fs::is_empty(fs::path(pdf).parent_path())) << "temporaries left behind";
}

TEST(VectorExport, VectorPointsRespectTheBudget) {
  const std::string dir = out_dir("budget");
  renderer().draw(full_drawing(full_scene(20000), 640, 360));
  VectorOptions o;
  o.points_as_vectors = true;
  o.point_budget = 1000;
  renderer().export_vector(dir + "/small.svg", VectorFormat::Svg, o);
  o.point_budget = 20000;
  renderer().export_vector(dir + "/large.svg", VectorFormat::Svg, o);
  const auto small = fs::file_size(dir + "/small.svg"), large = fs::file_size(dir + "/large.svg");
  // Each view shows the points: ~2 x 19000 more points, at least ~60 bytes each.
  EXPECT_GT(large, small + 2 * 19000 * 30) << small << " vs " << large;
}

TEST(VectorExport, UnwritablePathGivesAClearErrorAndNoFile) {
  renderer().draw(full_drawing(full_scene(10), 320, 180));
  try {
    renderer().export_vector("/nonexistent_dir_mot3d/x.pdf", VectorFormat::Pdf, {});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_mot3d/x.pdf"), std::string::npos) << e.what();
  }
}

TEST(VectorExport, PlotPageHasAxisTitlesAndLegend) {
  MOT3D_REQUIRE_POPPLER();
  Page page;
  page.width = 500;
  page.height = 350;
  Plot p;
  p.x_label = "recall (fraction)";
  p.y_label = "MOTA (fraction)";
  p.series.push_back({"ours", {0, 0.5, 1}, {0.1, 0.6, 0.4}, palette_color(0), false});
  p.series.push_back({"baseline", {0, 0.5, 1}, {0.2, 0.3, 0.5}, palette_color(1), true});
  page.plots.push_back({p, {0, 0, 0.5, 1}});
  Plot b;
  b.kind = Plot::Kind::Bars;
  b.x_label = "sequence";
  b.y_label = "HOTA (fraction)";
  b.x_categories = {"0000", "0001"};
  b.series.push_back({"ours", {0, 1}, {0.5, 0.6}, palette_color(0), false});
  page.plots.push_back({b, {0.5, 0, 1, 1}});
  page.text.push_back({"(a)", 0.01, 0.01, {0, 0, 0}, 14, 0, false, true});
  const std::string pdf = out_dir("plot") + "/plot.pdf";
  renderer().draw(page);
  const Image png = renderer().read_back();
  renderer().export_vector(pdf, VectorFormat::Pdf, {});
  bool clean = false;
  const std::string text = test::pdf_text(pdf, &clean);
  EXPECT_TRUE(clean);
  for (const char* s : {"recall (fraction)", "MOTA (fraction)", "HOTA (fraction)", "ours", "baseline", "0001", "(a)"})
    EXPECT_NE(text.find(s), std::string::npos) << "missing '" << s << "' in:\n" << text;
  // The bar of 0.6 in the right half, in palette blue (0, 114, 178), somewhere in the PNG.
  std::size_t blue = 0;
  for (int y = 0; y < png.height; ++y)
    for (int x = png.width / 2; x < png.width; ++x) blue += png.at(x, y) == Rgb{0, 114, 178};
  EXPECT_GT(blue, 1000u);
}

}  // namespace
}  // namespace mot3d::viewer
