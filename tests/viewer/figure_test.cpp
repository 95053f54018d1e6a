// `mot3d figure` and `mot3d plot` end to end: the two example figures of examples/figures/
// built from data this test makes itself (simulator -> tracker twice -> evaluator), as
// docs/figures.md describes, then read back with poppler.
#include "vector_test_util.hpp"

#include <gtest/gtest.h>

#include <regex>

#include <filesystem>

namespace mot3d::test {
namespace {

namespace fs = std::filesystem;

// The repository layout the example specs expect, under a temporary root:
// ROOT/examples/figures/*.yaml and ROOT/output/figures/{data,states,tracks,...}.
class Figures : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new std::string(temp_dir("figures"));
    const std::string r = *root_, out = r + "/output/figures", log = r + "/steps.log";
    fs::create_directories(r + "/examples/figures");
    for (const char* f : {"qualitative.yaml", "results.yaml"})
      fs::copy_file(std::string(MOT3D_SOURCE_DIR) + "/examples/figures/" + f, r + "/examples/figures/" + f);
    const std::string data = out + "/data";
    const std::string steps[] = {
        "simulate --output " + data + " --sequence 0000 --quiet",
        "simulate --output " + data + " --sequence 0001 --scenario " + std::string(MOT3D_SOURCE_DIR) +
            "/examples/scenarios/crosswalk.yaml --no-clouds --quiet",
        "track --format kitti --detections " + data + "/detection --category all --calib " + data + "/calib --poses " +
            data + "/poses --output " + out + "/tracks --export-states " + out + "/states --quiet",
        "track --format kitti --detections " + data + "/detection --category all --calib " + data + "/calib --poses " +
            data + "/poses --output " + out + "/tracks_global --global-only --quiet",
        "eval --format kitti --gt " + data + "/label_02 --results " + out + "/tracks --category Car --iou 0.25 --json " +
            out + "/ours.json --quiet",
        "eval --format kitti --gt " + data + "/label_02 --results " + out + "/tracks_global --category Car --iou 0.25 "
            "--json " + out + "/global_only.json --quiet"};
    for (const auto& s : steps) {
      if (run_mot3d(s, log) != 0) {
        *setup_error_ = "mot3d " + s + " failed:\n" + slurp(log);
        return;
      }
    }
  }
  static void TearDownTestSuite() {
    delete root_;
    root_ = nullptr;
  }
  void SetUp() override { ASSERT_TRUE(setup_error_->empty()) << *setup_error_; }

  static std::string* root_;
  static std::string* setup_error_;
};
std::string* Figures::root_ = nullptr;
std::string* Figures::setup_error_ = new std::string;

TEST_F(Figures, QualitativeExampleBuildsPdfAndPng) {
  MOT3D_REQUIRE_POPPLER();
  const std::string r = *root_, stem = r + "/out/qualitative", log = r + "/q.log";
  ASSERT_EQ(run_mot3d("figure " + r + "/examples/figures/qualitative.yaml --output " + stem, log), 0) << slurp(log);
  EXPECT_EQ(pdf_pages(stem + ".pdf"), 1);
  bool clean = false;
  const std::string text = pdf_text(stem + ".pdf", &clean);
  EXPECT_TRUE(clean) << "poppler complained about " << stem << ".pdf";
  for (const char* s : {"(a) t = 3.0 s", "(b) t = 4.5 s", "(c) t = 6.0 s", "(d) chase view", "ground truth", "confidence"})
    EXPECT_NE(text.find(s), std::string::npos) << "missing '" << s << "' in:\n" << text;
  // No two words on top of each other, none cut by the page (4 panels at 17.8 x 5.4 cm).
  std::size_t words = 0;
  const auto [overlaps, cut] = test::pdf_word_crowding(stem + ".pdf", &words);
  EXPECT_GT(words, 40u);
  EXPECT_EQ(overlaps, 0);
  EXPECT_EQ(cut, 0);
  // Track labels in their short form for paper-size panels: "12 Ped 0.93".
  EXPECT_TRUE(std::regex_search(text, std::regex("[0-9]+ (Car|Ped|Cyc) [01]\\.[0-9][0-9]"))) << text;
  // 17.8 cm x 5.4 cm at 300 DPI.
  const std::string png = slurp(stem + ".png");
  ASSERT_GT(png.size(), 24u);
  auto be32 = [&](std::size_t at) {
    return (unsigned(static_cast<unsigned char>(png[at])) << 24) | (unsigned(static_cast<unsigned char>(png[at + 1])) << 16) |
           (unsigned(static_cast<unsigned char>(png[at + 2])) << 8) | unsigned(static_cast<unsigned char>(png[at + 3]));
  };
  EXPECT_EQ(be32(16), 2102u);
  EXPECT_EQ(be32(20), 638u);
  // The PDF page is the spec's 17.8 cm x 5.4 cm, not 2102 x 638 pt.
  const auto [w, h] = pdf_page_size_points(stem + ".pdf");
  EXPECT_NEAR(w, 17.8 / 2.54 * 72, 0.5);
  EXPECT_NEAR(h, 5.4 / 2.54 * 72, 0.5);
  if (have_program("pdffonts")) {
    const PdfFonts fonts = pdf_fonts(stem + ".pdf");
    EXPECT_GT(fonts.fonts, 0) << fonts.listing;
    EXPECT_EQ(fonts.not_embedded, 0) << fonts.listing;
  }
  // Measured 527,048 bytes; GL2PS alone wrote 4,770,650 (its raw 2102 x 638 background).
  EXPECT_LT(fs::file_size(stem + ".pdf"), 600000u);
}

TEST_F(Figures, ResultsExampleHasCurvesBarsAndBothSets) {
  MOT3D_REQUIRE_POPPLER();
  const std::string r = *root_, stem = r + "/out/results", log = r + "/r.log";
  ASSERT_EQ(run_mot3d("figure " + r + "/examples/figures/results.yaml --output " + stem + " --formats pdf,svg", log), 0)
      << slurp(log);
  EXPECT_EQ(pdf_pages(stem + ".pdf"), 1);
  const std::string text = pdf_text(stem + ".pdf");
  for (const char* s : {"(a) CLEAR MOT", "(b) HOTA over alpha", "(c) HOTA per sequence", "sMOTA", "MOTP", "DetA",
                        "AssA", "ours", "global-only", "0000", "0001", "recall (fraction)", "HOTA (fraction)"})
    EXPECT_NE(text.find(s), std::string::npos) << "missing '" << s << "' in:\n" << text;
  EXPECT_TRUE(!have_program("xmllint") || xml_well_formed(stem + ".svg"));
  EXPECT_TRUE(fs::exists(stem + ".png"));
  const auto [w, h] = pdf_page_size_points(stem + ".pdf");
  EXPECT_NEAR(w, 17.8 / 2.54 * 72, 0.5);
  EXPECT_NEAR(h, 5.5 / 2.54 * 72, 0.5);
  if (have_program("pdffonts")) {
    EXPECT_EQ(pdf_fonts(stem + ".pdf").not_embedded, 0) << pdf_fonts(stem + ".pdf").listing;
  }
  // Measured 136,971 bytes (fonts: 122 KB of it); GL2PS alone wrote 4,134,699.
  EXPECT_LT(fs::file_size(stem + ".pdf"), 160000u);
}

TEST_F(Figures, RenderPdfWithADpiHasThePrintedPageSize) {
  MOT3D_REQUIRE_POPPLER();
  const std::string r = *root_, data = r + "/output/figures/data", out = r + "/render_dpi", log = r + "/rd.log";
  ASSERT_EQ(run_mot3d("render --points " + data + "/velodyne --gt " + data + "/label_02 --calib " + data +
                          "/calib --poses " + data + "/poses --sequence 0000 --frames 5 --size 1280x720 --dpi 300 --pdf "
                          "--output " + out + " --quiet",
                      log),
            0)
      << slurp(log);
  const std::string pdf = out + "/pdf/000005.pdf";
  const auto [w, h] = pdf_page_size_points(pdf);
  EXPECT_NEAR(w, 1280 * 72 / 300.0, 0.5);  // 307.2 x 172.8 pt
  EXPECT_NEAR(h, 720 * 72 / 300.0, 0.5);
  bool clean = false;
  EXPECT_NE(pdf_text(pdf, &clean).find("frame 000005"), std::string::npos);
  EXPECT_TRUE(clean) << "poppler complained about " << pdf;
  if (have_program("pdffonts")) {
    EXPECT_EQ(pdf_fonts(pdf).not_embedded, 0) << pdf_fonts(pdf).listing;
  }
}

TEST_F(Figures, PlotCommandWritesEveryPlot) {
  MOT3D_REQUIRE_POPPLER();
  const std::string r = *root_, out = r + "/plots", log = r + "/p.log";
  ASSERT_EQ(run_mot3d("plot --results ours=" + r + "/output/figures/ours.json --results global-only=" + r +
                          "/output/figures/global_only.json --output " + out,
                      log),
            0)
      << slurp(log);
  for (const char* p : {"recall", "alpha", "sequences", "scores"}) {
    EXPECT_EQ(pdf_pages(out + "/" + p + ".pdf"), 1) << p;
    EXPECT_TRUE(fs::exists(out + "/" + p + ".png")) << p;
  }
  const auto [w, h] = pdf_page_size_points(out + "/scores.pdf");  // --width-cm 8.5 --height-cm 6 by default
  EXPECT_NEAR(w, 8.5 / 2.54 * 72, 0.5);
  EXPECT_NEAR(h, 6.0 / 2.54 * 72, 0.5);
  const std::string scores = pdf_text(out + "/scores.pdf");
  EXPECT_NE(scores.find("true positives"), std::string::npos) << scores;
  EXPECT_NE(scores.find("boxes (count)"), std::string::npos) << scores;
}

TEST_F(Figures, BadSpecNamesFileAndLineAndWritesNothing) {
  const std::string r = *root_, spec = r + "/bad.yaml", log = r + "/bad.log";
  std::ofstream(spec) << "page: {width: 10cm}\npanels:\n  - {plot: recall, resultz: []}\n";
  EXPECT_EQ(run_mot3d("figure " + spec + " --output " + r + "/bad_out", log), 1);
  EXPECT_NE(slurp(log).find(spec + ":3:"), std::string::npos) << slurp(log);
  EXPECT_FALSE(fs::exists(r + "/bad_out.png"));
  EXPECT_FALSE(fs::exists(r + "/bad_out.pdf"));
  std::ofstream(spec) << "panels:\n  - {frame: 999, dataset: x}\n";
  EXPECT_EQ(run_mot3d("figure " + spec + " --output " + r + "/bad_out", log), 1);
  EXPECT_NE(slurp(log).find("unknown dataset 'x'"), std::string::npos) << slurp(log);
}

}  // namespace
}  // namespace mot3d::test

namespace mot3d::test {
namespace {

// The side-by-side example builds from a copy of the tree in one command (it makes its own
// data), and its PDF has all four panels, no overlapping words and none cut by the page.
TEST(FigureExamples, SideBySideBuildsFromTheTreeInOneCommand) {
  MOT3D_REQUIRE_POPPLER();
  const std::string r = temp_dir("figure_sbs");
  for (const char* f : {"examples/figures/side_by_side.sh", "examples/figures/side_by_side.yaml",
                        "examples/figures/identity.yaml", "examples/scenarios/crosswalk.yaml"}) {
    fs::create_directories(fs::path(r + "/" + f).parent_path());
    fs::copy_file(std::string(MOT3D_SOURCE_DIR) + "/" + f, r + "/" + f);
  }
  const std::string build = fs::path(MOT3D_BINARY).parent_path().string();
  const std::string log = r + "/sbs.log";
  ASSERT_EQ(std::system(("bash '" + r + "/examples/figures/side_by_side.sh' '" + build + "' > '" + log + "' 2>&1").c_str()), 0)
      << slurp(log);
  const std::string pdf = r + "/output/figures/side_by_side.pdf";
  const std::string text = pdf_text(pdf);
  for (const char* t : {"(a) ground, t = 4.0 s", "(b) seed, t = 4.0 s", "(c) ground, t = 6.0 s", "(d) seed, t = 6.0 s",
                        "colour: identity"})
    EXPECT_NE(text.find(t), std::string::npos) << "missing '" << t << "' in:\n" << text;
  const auto [overlaps, cut] = pdf_word_crowding(pdf);
  EXPECT_EQ(overlaps, 0);
  EXPECT_EQ(cut, 0);
  fs::remove_all(r);
}

}  // namespace
}  // namespace mot3d::test

