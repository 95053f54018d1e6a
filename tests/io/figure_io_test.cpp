// Readers for figures: the evaluator's JSON report (read back for plots) and figure specs.
#include "mot3d/io/errors.hpp"
#include "mot3d/io/eval_json.hpp"
#include "mot3d/io/figure_spec.hpp"

#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace mot3d::io {
namespace {

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}

// The shape report_to_json writes (src/eval/report.cpp), cut down to what the reader keeps.
const char* kReport = R"({"classes": [{"class": "car", "sAMOTA": 0.9, "AMOTA": 0.4, "HOTA": 0.7,
  "recall_points": [
    {"threshold": 0.2, "recall_point": 0.5, "Recall": 0.52, "sMOTA": 0.8, "MOTA": 0.4, "MOTP": 0.7, "TP": 50, "FP": 9},
    {"threshold": 0.6, "recall_point": 0.9, "Recall": 0.91, "sMOTA": 0.7, "MOTA": -0.2, "MOTP": null, "TP": 90, "FP": 30}],
  "hota": {"alpha": [0.05, 0.5], "HOTA_alpha": [0.8, 0.6], "DetA_alpha": [0.9, 0.7], "AssA_alpha": [0.7, 0.5]},
  "per_sequence": [{"sequence": "0000", "MOTA": 0.5, "MOTP": 0.8, "Recall": 0.6, "IDS": 2,
                    "hota": {"HOTA": 0.6, "DetA": 0.7, "AssA": 0.5}}]}]})";

TEST(EvalJson, ReadsCurvesAndSequences) {
  const std::string d = test::temp_dir("eval_json");
  const EvalResults r = read_eval_json(write(d, "r.json", kReport));
  ASSERT_EQ(r.classes.size(), 1u);
  const EvalClass* c = r.find("car");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(r.find("pedestrian"), nullptr);
  ASSERT_EQ(c->recall_points.size(), 2u);
  EXPECT_DOUBLE_EQ(c->recall_points[1].mota, -0.2);
  EXPECT_TRUE(std::isnan(c->recall_points[1].motp)) << "null is written for NaN";
  EXPECT_EQ(c->recall_points[1].fp, 30);
  EXPECT_EQ(c->alpha.size(), 2u);
  EXPECT_DOUBLE_EQ(c->assa_alpha[1], 0.5);
  ASSERT_EQ(c->sequences.size(), 1u);
  EXPECT_EQ(c->sequences[0].name, "0000");
  EXPECT_DOUBLE_EQ(c->sequences[0].deta, 0.7);
}

TEST(EvalJson, BadReportsNameTheFileAndTheProblem) {
  const std::string d = test::temp_dir("eval_json_bad");
  auto error_of = [&](const std::string& text) {
    try {
      read_eval_json(write(d, "bad.json", text));
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("{not json").find("bad.json:0: not valid JSON"), std::string::npos);
  // Found by fuzzing: a number beyond double's range was nlohmann's out_of_range, not a
  // ParseError, and left the reader without the file's name.
  EXPECT_NE(error_of("{\"classes\": 0.6e666}").find("bad.json:0: not valid JSON: "), std::string::npos);
  EXPECT_NE(error_of("{}").find("missing key 'classes'"), std::string::npos);
  std::string over = kReport;
  over.replace(over.find("\"sMOTA\": 0.8"), 12, "\"sMOTA\": 1.8");
  EXPECT_NE(error_of(over).find("not a fraction"), std::string::npos);
  std::string uneven = kReport;
  uneven.replace(uneven.find("[0.7, 0.5]"), 10, "[0.7]");
  EXPECT_NE(error_of(uneven).find("differ in length"), std::string::npos);
  EXPECT_THROW(read_eval_json(d + "/missing.json"), ParseError);
}

TEST(FigureSpec, ReadsPageDatasetsAndPanels) {
  const std::string d = test::temp_dir("figure_spec");
  // The paths must exist and be of their kind (clouds, a folder or file, result files).
  std::filesystem::create_directories(d + "/data/velodyne/0001");
  std::filesystem::create_directories(d + "/abs/states");
  std::filesystem::create_directories(d + "/r");
  write(d, "data/velodyne/0001/000000.bin", "");
  write(d, "r/ours.json", "{}");
  write(d, "b.json", "{}");
  const std::string p = write(d, "fig.yaml", R"(page: {width: 8.5cm, height: 60mm, dpi: 200, columns: 2}
datasets:
  sim: {points: data/velodyne, tracks: ABS/states, sequence: "0001"}
panels:
  - {frame: 12, view: chase, title: "t = 1.2 s", layers: [points, tracks], camera: {behind_m: 9}}
  - {plot: sequences, metric: MOTA, results: [{file: r/ours.json}, {label: base, file: b.json}]}
)");
  {  // an absolute path is kept as it is
    std::ifstream in(p);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("ABS"), 3, d + "/abs");
    write(d, "fig.yaml", text);
  }
  const FigureSpec s = read_figure_spec(p);
  EXPECT_NEAR(s.width_in, 8.5 / 2.54, 1e-12);
  EXPECT_NEAR(s.height_in, 60 / 25.4, 1e-12);
  EXPECT_EQ(s.dpi, 200);
  EXPECT_EQ(s.datasets.at("sim").points, d + "/data/velodyne") << "relative to the spec";
  EXPECT_EQ(s.datasets.at("sim").tracks, d + "/abs/states");
  ASSERT_EQ(s.panels.size(), 2u);
  EXPECT_EQ(s.panels[0].dataset, "sim") << "the only dataset is the default";
  EXPECT_EQ(s.panels[0].view, "chase");
  EXPECT_EQ(*s.panels[0].camera.behind_m, 9);
  EXPECT_EQ(s.panels[0].layers->size(), 2u);
  EXPECT_EQ(s.panels[1].kind, FigurePanel::Kind::Plot);
  EXPECT_EQ(s.panels[1].results[0].label, "ours") << "label defaults to the file's stem";
  EXPECT_EQ(s.panels[1].results[1].file, d + "/b.json");
}

TEST(FigureSpec, ErrorsNameFileLineAndKey) {
  const std::string d = test::temp_dir("figure_spec_bad");
  auto error_of = [&](const std::string& text) {
    try {
      read_figure_spec(write(d, "bad.yaml", text));
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  write(d, "a.json", "{}");  // results files must exist
  EXPECT_NE(error_of("page: {width: 10pt}\npanels: [{plot: recall, results: [{file: a.json}]}]\n").find("bad.yaml:1:"),
            std::string::npos);
  EXPECT_NE(error_of("panels:\n  - {frame: 1, dataset: nope}\n").find("unknown dataset 'nope'"), std::string::npos);
  EXPECT_NE(error_of("panels:\n  - {plot: recall, results: [{file: a.json}], colour: red}\n").find("bad.yaml:2: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("datasets: {s: {}}\npanels:\n  - {frame: 1, layers: [points, boxes]}\n").find("'boxes' is not one of"),
            std::string::npos);
  EXPECT_NE(error_of("page: {width: 60in, dpi: 1000}\npanels: [{plot: alpha, results: [{file: a.json}]}]\n")
                .find("page too large"),
            std::string::npos);
  EXPECT_NE(error_of("page: {columns: 1}\npanels: [{plot: alpha, span: 2, results: [{file: a.json}]}]\n").find("span"),
            std::string::npos);
  EXPECT_NE(error_of("page: {dpi: 300}\n").find("no panels"), std::string::npos);
  // A dataset named by a mapping (YAML's explicit `? key`) is refused at its line, not thrown
  // out of yaml-cpp as a conversion error (found by fuzz_figure_spec).
  EXPECT_NE(error_of("datasets:\n ? sim:\n    points: x\n").find("bad.yaml:2: key 'datasets': a dataset name must be a plain name"),
            std::string::npos)
      << error_of("datasets:\n ? sim:\n    points: x\n");
}

}  // namespace
}  // namespace mot3d::io
