// mot3d::eval::compare_results on hand-made result pairs with known differences.
#include "mot3d/eval/compare.hpp"
#include "mot3d/io/errors.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace mot3d;
using eval::CompareOptions;
using eval::ResultSet;

namespace {

// A car (l 3.9 m along camera +x, w 1.6 m, h 1.5 m) at (x, 1.6, z).
io::KittiObject car(int frame, int id, double x, double z, const char* type = "Car") {
  io::KittiObject o;
  o.frame = frame;
  o.track_id = id;
  o.type = type;
  o.image_box = {500, 150, 560, 250};
  o.box = {1.5, 1.6, 3.9, x, 1.6, z, 0.0};
  o.score = 0.9;
  return o;
}

ResultSet one_sequence(std::vector<io::KittiObject> objects, const std::string& name = "0000") {
  ResultSet s;
  s.label = "set";
  s.sequences.push_back({name, std::move(objects), name + ".txt"});
  return s;
}

// Two cars 10 m apart, ids 1 and 2, frames 0..9, driving 0.1 m per frame.
std::vector<io::KittiObject> two_cars() {
  std::vector<io::KittiObject> v;
  for (int f = 0; f < 10; ++f) {
    v.push_back(car(f, 1, 0.1 * f, 20));
    v.push_back(car(f, 2, 0.1 * f, 30));
  }
  return v;
}

CompareOptions car_only() {
  CompareOptions o;
  o.categories = {Category::Car};
  return o;
}

}  // namespace

TEST(Compare, IdenticalSetsAgreeEverywhere) {
  const auto r = eval::compare_results(one_sequence(two_cars()), one_sequence(two_cars()), car_only());
  EXPECT_TRUE(r.total.identical());
  EXPECT_EQ(r.total.boxes_a, 20);
  EXPECT_EQ(r.total.matched, 20);
  EXPECT_EQ(r.total.frames, 10);
  EXPECT_EQ(r.total.differing_frames, 0);
  EXPECT_NEAR(r.total.mean_iou(), 1.0, 1e-12);
  EXPECT_TRUE(r.differences.empty());
}

TEST(Compare, ExtraBoxInB) {
  auto b = two_cars();
  b.push_back(car(3, 9, -20, 40));
  const auto r = eval::compare_results(one_sequence(two_cars()), one_sequence(b), car_only());
  EXPECT_EQ(r.total.matched, 20);
  EXPECT_EQ(r.total.only_a, 0);
  EXPECT_EQ(r.total.only_b, 1);
  EXPECT_EQ(r.total.differing_frames, 1);
  ASSERT_EQ(r.differences.size(), 1u);
  EXPECT_EQ(r.differences[0].frame, 3);
  EXPECT_EQ(r.differences[0].only_b, std::vector<int>{9});
  EXPECT_TRUE(r.differences[0].only_a.empty());
  EXPECT_DOUBLE_EQ(r.total.matched_fraction_b(), 20.0 / 21.0);
  EXPECT_EQ(r.total.moved, 0);  // 20 m from anything
}

TEST(Compare, MissingBoxInBKeepsIdentitiesAcrossTheGap) {
  auto b = two_cars();
  b.erase(b.begin() + 10);  // frame 5, car 1
  const auto r = eval::compare_results(one_sequence(two_cars()), one_sequence(b), car_only());
  EXPECT_EQ(r.total.only_a, 1);
  EXPECT_EQ(r.total.only_b, 0);
  EXPECT_EQ(r.total.id_changes_a, 0);
  EXPECT_EQ(r.total.id_changes_b, 0);
  ASSERT_EQ(r.differences.size(), 1u);
  EXPECT_EQ(r.differences[0].frame, 5);
  EXPECT_EQ(r.differences[0].only_a, std::vector<int>{1});
}

TEST(Compare, SwappedIdsCountOnBothSides) {
  auto b = two_cars();
  for (auto& o : b)
    if (o.frame >= 5) o.track_id = 3 - o.track_id;  // 1 <-> 2 from frame 5
  const auto r = eval::compare_results(one_sequence(two_cars()), one_sequence(b), car_only());
  EXPECT_EQ(r.total.matched, 20);
  EXPECT_EQ(r.total.only_a + r.total.only_b, 0);
  EXPECT_EQ(r.total.id_changes_b, 2);  // A's tracks 1 and 2 each see their B partner change
  EXPECT_EQ(r.total.id_changes_a, 2);  // and so do B's
  ASSERT_EQ(r.differences.size(), 1u);
  const auto& d = r.differences[0];
  EXPECT_EQ(d.frame, 5);
  ASSERT_EQ(d.id_changes_b.size(), 2u);
  EXPECT_EQ(d.id_changes_b[0].kept, 1);
  EXPECT_EQ(d.id_changes_b[0].from, 1);
  EXPECT_EQ(d.id_changes_b[0].to, 2);
}

TEST(Compare, ANewIdInBIsAChangeInBOnly) {
  auto b = two_cars();
  for (auto& o : b)
    if (o.frame >= 4 && o.track_id == 1) o.track_id = 7;  // B breaks car 1 into 1 and 7
  const auto r = eval::compare_results(one_sequence(two_cars()), one_sequence(b), car_only());
  EXPECT_EQ(r.total.id_changes_b, 1);
  EXPECT_EQ(r.total.id_changes_a, 0);
  ASSERT_EQ(r.differences.size(), 1u);
  EXPECT_EQ(r.differences[0].frame, 4);
  EXPECT_EQ(r.differences[0].id_changes_b[0].from, 1);
  EXPECT_EQ(r.differences[0].id_changes_b[0].to, 7);
  // Seen from the other side: A breaks the track where B keeps it.
  const auto s = eval::compare_results(one_sequence(b), one_sequence(two_cars()), car_only());
  EXPECT_EQ(s.total.id_changes_a, 1);
  EXPECT_EQ(s.total.id_changes_b, 0);
}

TEST(Compare, FramesShiftedByOne) {
  // One car at 1 m per frame along its heading; B is A one frame late. Successive boxes
  // overlap with 3D IoU (3.9 - 1) / (3.9 + 1) = 0.59.
  std::vector<io::KittiObject> a, b;
  for (int f = 0; f < 8; ++f) {
    a.push_back(car(f, 1, 1.0 * f, 20));
    b.push_back(car(f + 1, 1, 1.0 * f, 20));
  }
  auto o = car_only();
  auto r = eval::compare_results(one_sequence(a), one_sequence(b), o);
  EXPECT_EQ(r.total.matched, 0);
  EXPECT_EQ(r.total.only_a, 8);
  EXPECT_EQ(r.total.only_b, 8);
  EXPECT_EQ(r.total.frames, 9);
  EXPECT_EQ(r.total.differing_frames, 9);
  EXPECT_EQ(r.total.moved, 7);  // frames 1..7: the same car, IoU 0.59 in [0.25, 0.9)
  ASSERT_EQ(r.differences[1].moved.size(), 1u);
  EXPECT_NEAR(r.differences[1].moved[0].iou, 2.9 / 4.9, 1e-9);
  o.moved_iou = 0;
  EXPECT_EQ(eval::compare_results(one_sequence(a), one_sequence(b), o).total.moved, 0);
  o.iou_threshold = 0.5;
  r = eval::compare_results(one_sequence(a), one_sequence(b), o);
  EXPECT_EQ(r.total.matched, 7);  // frames 1..7
  EXPECT_EQ(r.total.only_a, 1);   // frame 0
  EXPECT_EQ(r.total.only_b, 1);   // frame 8
  EXPECT_NEAR(r.total.mean_iou(), 2.9 / 4.9, 1e-9);
}

TEST(Compare, MatchesTheMostPairsThenTheLargestIoU) {
  // A box between two B boxes: the greedy best pair would leave one B box unmatched.
  std::vector<io::KittiObject> a{car(0, 1, 0.0, 20), car(0, 2, 0.9, 20)};
  std::vector<io::KittiObject> b{car(0, 5, 0.5, 20), car(0, 6, 1.6, 20)};
  auto o = car_only();
  o.iou_threshold = 0.5;  // IoU(a2,b5) 0.81 (best pair), (a1,b5) 0.77, (a2,b6) 0.70, (a1,b6) 0.42
  const auto r = eval::compare_results(one_sequence(a), one_sequence(b), o);
  EXPECT_EQ(r.total.matched, 2);
}

TEST(Compare, ClassesAreComparedSeparatelyAndFiltered) {
  std::vector<io::KittiObject> a{car(0, 1, 0, 20), car(0, 2, 5, 10, "Pedestrian")};
  std::vector<io::KittiObject> b{car(0, 1, 0, 20, "Pedestrian"), car(0, 2, 5, 10, "Pedestrian")};
  CompareOptions o;  // every class
  auto r = eval::compare_results(one_sequence(a), one_sequence(b), o);
  ASSERT_EQ(r.classes.size(), 3u);
  EXPECT_EQ(r.classes[0].counts.only_a, 1);  // Car only in A
  EXPECT_EQ(r.classes[1].counts.only_b, 1);  // Pedestrian only in B
  EXPECT_EQ(r.classes[1].counts.matched, 1);
  EXPECT_EQ(r.total.boxes_a, 2);
  EXPECT_EQ(r.sequences.size(), 3u);  // one row per class and sequence
  o.categories = {Category::Pedestrian};
  r = eval::compare_results(one_sequence(a), one_sequence(b), o);
  EXPECT_EQ(r.total.boxes_a, 1);
  EXPECT_EQ(r.total.only_a, 0);
}

TEST(Compare, ListsTheFirstDifferingFramesBySequenceThenFrame) {
  ResultSet a, b;
  a.label = "a";
  b.label = "b";
  for (const char* name : {"0001", "0000"}) {
    std::vector<io::KittiObject> v;
    for (int f = 0; f < 6; ++f) v.push_back(car(f, 1, 0, 20));
    a.sequences.push_back({name, v, name});
    b.sequences.push_back({name, {}, name});  // B has nothing
  }
  auto o = car_only();
  o.max_listed_frames = 3;
  const auto r = eval::compare_results(a, b, o);
  EXPECT_EQ(r.total.differing_frames, 12);
  ASSERT_EQ(r.differences.size(), 3u);
  EXPECT_EQ(r.differences[0].sequence, "0000");
  EXPECT_EQ(r.differences[2].frame, 2);
}

TEST(Compare, SequenceOnOneSideOnlyIsComparedAsEmptyWithAWarning) {
  ResultSet a = one_sequence(two_cars());
  a.sequences.push_back({"0001", {car(0, 1, 0, 20)}, "0001.txt"});
  const auto r = eval::compare_results(a, one_sequence(two_cars()), car_only());
  EXPECT_EQ(r.total.only_a, 1);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("0001 missing from B"), std::string::npos);
}

TEST(Compare, RejectsDuplicateIdsAndBadOptions) {
  auto a = two_cars();
  a.push_back(car(2, 1, 50, 50));
  EXPECT_THROW(eval::compare_results(one_sequence(a), one_sequence(two_cars()), car_only()), io::ParseError);
  auto o = car_only();
  o.iou_threshold = 0;
  EXPECT_THROW(eval::compare_results(one_sequence(two_cars()), one_sequence(two_cars()), o), std::invalid_argument);
}

TEST(Compare, JsonHoldsCountsAndDifferences) {
  auto b = two_cars();
  b.push_back(car(3, 9, -20, 40));
  const auto r = eval::compare_results(one_sequence(two_cars()), one_sequence(b), car_only());
  const auto j = nlohmann::json::parse(eval::comparison_to_json(r));
  EXPECT_EQ(j["total"]["only_b"], 1);
  EXPECT_EQ(j["total"]["matched"], 20);
  EXPECT_DOUBLE_EQ(j["total"]["matched_fraction_b"].get<double>(), 20.0 / 21.0);
  EXPECT_EQ(j["iou_threshold"], 0.9);
  ASSERT_EQ(j["classes"].size(), 1u);
  EXPECT_EQ(j["classes"][0]["class"], "Car");
  ASSERT_EQ(j["sequences"].size(), 1u);
  EXPECT_EQ(j["sequences"][0]["sequence"], "0000");
  ASSERT_EQ(j["differences"].size(), 1u);
  EXPECT_EQ(j["differences"][0]["frame"], 3);
  EXPECT_EQ(j["differences"][0]["only_b"][0], 9);
  EXPECT_EQ(j["total"]["moved"], 0);
  EXPECT_TRUE(j["differences"][0]["moved"].empty());
  const std::string text = eval::format_comparison(r);
  EXPECT_NE(text.find("only in B: 9"), std::string::npos) << text;
}

TEST(CompareRead, PerClassFoldersEqualOneMixedFolder) {
  namespace fs = std::filesystem;
  const std::string dir = test::temp_dir("compare_read");
  fs::create_directories(dir + "/mixed");
  fs::create_directories(dir + "/split/twc_Car");
  fs::create_directories(dir + "/split/twc_Pedestrian");
  const auto car_line = io::format_kitti_object(car(0, 1, 0, 20));
  const auto ped_line = io::format_kitti_object(car(0, 1, 5, 10, "Pedestrian"));
  const auto van_line = io::format_kitti_object(car(0, 4, 9, 30, "Van"));
  std::ofstream(dir + "/mixed/0000.txt") << car_line << "\n" << ped_line << "\n" << van_line << "\n";
  std::ofstream(dir + "/split/twc_Car/0000.txt") << car_line << "\n";
  std::ofstream(dir + "/split/twc_Pedestrian/0000.txt") << ped_line << "\n";
  CompareOptions o;
  const auto r = eval::compare_result_folders(dir + "/mixed", dir + "/split", o);
  EXPECT_TRUE(r.total.identical());
  EXPECT_EQ(r.total.boxes_a, 2);  // the Van line is no class of the comparison
  EXPECT_EQ(r.total.matched, 2);
  const auto one = eval::read_result_set(dir + "/mixed/0000.txt", o.categories);
  ASSERT_EQ(one.sequences.size(), 1u);
  EXPECT_EQ(one.sequences[0].name, "0000");
}

TEST(CompareRead, ErrorsNameTheFileAndLine) {
  namespace fs = std::filesystem;
  const std::string dir = test::temp_dir("compare_bad");
  fs::create_directories(dir + "/bad");
  std::ofstream(dir + "/bad/0000.txt") << io::format_kitti_object(car(0, 1, 0, 20)) << "\n0 2 Car 0 0\n";
  try {
    eval::read_result_set(dir + "/bad", {Category::Car});
    FAIL() << "no error";
  } catch (const io::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("0000.txt:2:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(eval::read_result_set(dir + "/missing", {Category::Car}), io::ParseError);
  fs::create_directories(dir + "/empty");
  EXPECT_THROW(eval::read_result_set(dir + "/empty", {Category::Car}), io::ParseError);
}
