// Cross-validation folds, run descriptions and shard parts: what a merge accepts and refuses.
#include "mot3d/eval/crossval_parts.hpp"
#include "mot3d/io/errors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

using namespace mot3d;
using namespace mot3d::eval;

CrossvalRun small_run() {
  CrossvalRun r;
  r.setup.gt_dir = "/data/label_02";
  r.setup.sequences = {"0000", "0001", "0002"};
  r.setup.folds = leave_one_sequence_out(r.setup.sequences);
  r.setup.cells = box_quality_cells();
  r.candidates = {{"a", "preset: kitti\n", ""}, {"b", "", "/results/b"}};
  r.detections = "/data/detection";
  return r;
}

// The parts of `shards` shards, item k's text "k".
std::vector<CrossvalPart> parts_of(const CrossvalRun& run, std::size_t shards) {
  std::vector<CrossvalPart> out;
  for (std::size_t i = 0; i < shards; ++i) {
    CrossvalPart p;
    p.shard = {i, shards};
    p.run = run;
    p.fingerprint = crossval_fingerprint(run);
    p.path = "part" + std::to_string(i);
    for (std::size_t k = 0; k < crossval_items(run).size(); ++k)
      if (p.shard.owns(k)) p.results.emplace_back(k, std::to_string(k));
    out.push_back(p);
  }
  return out;
}

TEST(CrossvalFolds, CellsAndGroups) {
  EXPECT_EQ(box_quality_cells().size(), 7u);
  EXPECT_EQ(cell_name({Category::Car, 0.7}), "Car@0.7");
  const CrossvalCell c = parse_cell("pedestrian@0.5", "--cells");
  EXPECT_EQ(c.category, Category::Pedestrian);
  EXPECT_EQ(c.iou, 0.5);
  EXPECT_THROW(parse_cell("Car", "--cells"), std::invalid_argument);
  EXPECT_THROW(parse_cell("Truck@0.5", "--cells"), std::invalid_argument);
  EXPECT_THROW(parse_cell("Car@1.5", "--cells"), std::invalid_argument);

  const auto folds = leave_one_group_out({"0000", "0001", "0002"}, {{"0000", "x"}, {"0002", "y"}, {"0001", "x"}}, "g.txt");
  ASSERT_EQ(folds.size(), 2u);
  EXPECT_EQ(folds[0].name, "x");
  EXPECT_EQ(folds[0].sequences, (std::vector<std::string>{"0000", "0001"}));
  try {
    leave_one_group_out({"0000", "0001"}, {{"0000", "x"}}, "g.txt");
    FAIL();
  } catch (const io::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("sequence 0001 is in 0 groups"), std::string::npos) << e.what();
  }
  EXPECT_THROW(leave_one_group_out({"0000"}, {{"0000", "x"}, {"0009", "y"}}, "g.txt"), io::ParseError);
  EXPECT_THROW(leave_one_group_out({"0000"}, {{"0000", "x"}, {"0000", "y"}}, "g.txt"), io::ParseError);
}

TEST(CrossvalParts, RunDescriptionRoundTripsAndFingerprints) {
  const CrossvalRun r = small_run();
  const CrossvalRun back = crossval_run_from_json(crossval_run_json(r), "x");
  EXPECT_EQ(crossval_run_json(back), crossval_run_json(r));
  EXPECT_EQ(crossval_fingerprint(back).size(), 16u);
  CrossvalRun other = r;
  other.setup.bootstrap.seed = 2;
  EXPECT_NE(crossval_fingerprint(other), crossval_fingerprint(r));
  EXPECT_EQ(crossval_items(r).size(), 6u);
  EXPECT_EQ(crossval_items(r)[4].candidate, 1u);
  EXPECT_EQ(crossval_items(r)[4].sequence, 1u);
}

TEST(CrossvalParts, MergeGivesEveryItemInOrder) {
  const CrossvalRun r = small_run();
  for (std::size_t n : {1u, 2u, 4u, 7u}) {
    auto parts = parts_of(r, n);
    std::reverse(parts.begin(), parts.end());
    const auto texts = merge_crossval_parts(parts);
    ASSERT_EQ(texts.size(), 6u);
    for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(texts[k], std::to_string(k)) << n << " shards";
  }
}

TEST(CrossvalParts, MergeRefusesMissingDuplicatedAndForeignParts) {
  const CrossvalRun r = small_run();
  auto expect_refusal = [](const std::vector<CrossvalPart>& parts, const std::string& words) {
    try {
      merge_crossval_parts(parts);
      ADD_FAILURE() << "accepted; expected: " << words;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  auto parts = parts_of(r, 3);
  expect_refusal({parts[0], parts[2]}, "1 of 3 parts missing: 1/3");
  expect_refusal({parts[0], parts[1], parts[1], parts[2]}, "shard 1/3 given twice: part1 and part1");
  CrossvalRun other = r;
  other.candidates[0].config_yaml = "preset: seed\n";
  auto foreign = parts_of(other, 3);
  expect_refusal({parts[0], foreign[1], parts[2]}, "part1: part of another run");
  auto four = parts_of(r, 4);
  expect_refusal({parts[0], parts[1], four[2]}, "shard 2/4 of 4 parts");
  auto incomplete = parts;
  incomplete[1].results.pop_back();
  expect_refusal(incomplete, "item 4 missing");
}

TEST(CrossvalParts, PartFileRoundTripsAndRefusesEdits) {
  namespace fs = std::filesystem;
  const std::string dir = (fs::temp_directory_path() / ("mot3d_crossval_parts_" + std::to_string(::getpid()))).string();
  fs::create_directories(dir);
  const CrossvalRun r = small_run();
  auto parts = parts_of(r, 2);
  const std::string path = dir + "/" + crossval_part_file_name(parts[1].shard);
  std::ofstream(path) << crossval_part_json(parts[1]);
  EXPECT_EQ(crossval_part_files(dir), std::vector<std::string>{path});
  const CrossvalPart back = read_crossval_part(path);
  EXPECT_EQ(back.shard.text(), "1/2");
  EXPECT_EQ(back.results, parts[1].results);
  EXPECT_EQ(crossval_part_json(back), crossval_part_json(parts[1]));

  // An edited description no longer matches its fingerprint.
  std::string text = crossval_part_json(parts[1]);
  text.replace(text.find("/data/label_02"), 14, "/data/label_03");
  std::ofstream(path) << text;
  try {
    read_crossval_part(path);
    FAIL();
  } catch (const io::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("does not match"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "{\"format\": \"something else\"}";
  EXPECT_THROW(read_crossval_part(path), io::ParseError);
  fs::remove_all(dir);
  EXPECT_THROW(crossval_part_files(dir), io::ParseError);
}

}  // namespace
