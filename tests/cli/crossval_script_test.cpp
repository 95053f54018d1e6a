// bench/crossval.sh on a hand-made dataset of three one-car sequences and result folders
// whose per-fold sAMOTA is known: a perfect result (P on every fold) or none (0).
#include "mot3d/io/kitti.hpp"
#include "run_binary.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr int kFrames = 10;

// The car of every sequence, frame f; `score` set for a result line.
std::string car_line(int frame, std::optional<double> score) {
  mot3d::io::KittiObject o;
  o.frame = frame;
  o.track_id = 1;
  o.type = "Car";
  o.image_box = {500, 150, 560, 250};
  o.box = {1.5, 1.6, 3.9, 0.5 * frame, 1.6, 20, 0};
  o.score = score;
  return mot3d::io::format_kitti_object(o) + "\n";
}

void write_sequence(const std::string& dir, const std::string& seq, bool with_car, std::optional<double> score) {
  fs::create_directories(dir);
  std::ofstream f(dir + "/" + seq + ".txt");
  for (int i = 0; with_car && i < kFrames; ++i) f << car_line(i, score);
}

// The table's cells of the row `| car | ... | label | ...`, trimmed; empty if there is none.
std::vector<std::string> row_of(const std::string& table, const std::string& label) {
  std::istringstream in(table);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream cs(line);
    for (std::string c; std::getline(cs, c, '|');) {
      const auto b = c.find_first_not_of(' '), e = c.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : c.substr(b, e - b + 1));
    }
    if (cells.size() > 3 && cells[1] == "car" && cells[3] == label) return cells;
  }
  return {};
}

}  // namespace

// Three folds, each one car in 10 frames; P is the sAMOTA of a fold with the car reported
// exactly, 0 of one with nothing reported. The first candidate has P, P, 0.
TEST(CrossvalScript, PairedRecordAndBootstrapIntervalOfKnownFolds) {
  const std::string dir = mot3d::test::temp_dir("crossval"), data = dir + "/data";
  fs::create_directories(data + "/detection");
  const std::vector<std::string> seqs{"0000", "0001", "0002"};
  for (const auto& s : seqs) write_sequence(data + "/label_02", s, true, std::nullopt);
  // Which folds each result folder has the car on.
  const std::vector<std::pair<std::string, std::vector<bool>>> results{
      {"a", {true, true, false}},   // first candidate: P, P, 0
      {"same", {true, true, false}},
      {"swap", {true, false, true}},  // P, 0, P: differences 0, -P, +P
      {"all", {true, true, true}},    // P, P, P: differences 0, 0, +P
      {"none", {false, false, false}}};
  std::string args;
  for (const auto& [name, on] : results) {
    for (std::size_t k = 0; k < seqs.size(); ++k) write_sequence(dir + "/" + name, seqs[k], on[k], 0.9);
    args += " '" + name + "=@" + dir + "/" + name + "'";
  }
  const std::string bin_dir = fs::path(MOT3D_BINARY).parent_path().string();
  const std::string log = dir + "/table.md";
  ASSERT_EQ(mot3d::test::run_shell("DATA='" + data + "' CLASSES=Car '" MOT3D_SOURCE_DIR "/bench/crossval.sh' -b '" +
                                       bin_dir + "'" + args,
                                   log),
            0)
      << mot3d::test::slurp(log);
  const std::string table = mot3d::test::slurp(log);
  ASSERT_NE(table.find("won-lost | delta [95% interval]"), std::string::npos) << table;

  const auto a = row_of(table, "a");
  ASSERT_EQ(a.size(), 20u) << table;
  EXPECT_EQ(a[2], "3");  // folds
  EXPECT_EQ(a[16], "—");
  EXPECT_EQ(a[17], "—");
  const double p = std::stod(row_of(table, "all")[4]);  // the mean of P, P, P
  ASSERT_GT(p, 1.0) << table;  // whatever the protocol gives a constant-score track
  EXPECT_NEAR(std::stod(a[4]), 2 * p / 3, 0.01);

  // Identical results: no fold decided, no difference.
  EXPECT_EQ(row_of(table, "same")[16], "0–0");
  EXPECT_EQ(row_of(table, "same")[17], "+0.00 [+0.00, +0.00]");

  // Differences 0, -P, +P: one won, one lost, mean 0. Each of the 27 resamples of three
  // folds is equally likely; the all -P one (1 in 27 > 2.5 %) and the all +P one bound it.
  char expect[64];
  std::snprintf(expect, sizeof expect, "+0.00 [%+.2f, %+.2f]", -p, p);
  EXPECT_EQ(row_of(table, "swap")[16], "1–1");
  EXPECT_EQ(row_of(table, "swap")[17], expect) << table;

  // Differences 0, 0, +P: mean P / 3; the all-zero resample has 8 in 27, all +P 1 in 27.
  std::snprintf(expect, sizeof expect, "%+.2f [+0.00, %+.2f]", p / 3, p);
  EXPECT_EQ(row_of(table, "all")[16], "1–0");
  EXPECT_EQ(row_of(table, "all")[17], expect) << table;

  // Nothing reported: loses both folds the first one has, ties the empty one.
  std::snprintf(expect, sizeof expect, "%+.2f [%+.2f, +0.00]", -2 * p / 3, -p);
  EXPECT_EQ(row_of(table, "none")[16], "0–2");
  EXPECT_EQ(row_of(table, "none")[17], expect) << table;
  fs::remove_all(dir);
}

// FOLDS=file: each group of sequences is one fold, held out and scored together.
TEST(CrossvalScript, GroupsOfSequencesAreFolds) {
  const std::string dir = mot3d::test::temp_dir("crossval_groups"), data = dir + "/data";
  fs::create_directories(data + "/detection");
  const std::vector<std::string> seqs{"0000", "0001", "0002"};
  for (const auto& s : seqs) {
    write_sequence(data + "/label_02", s, true, std::nullopt);
    write_sequence(dir + "/a", s, s != "0002", 0.9);  // the car on 0000 and 0001 only
    write_sequence(dir + "/b", s, s == "0002", 0.9);  // on 0002 only
  }
  std::ofstream(dir + "/groups.txt") << "# sequence group\n0000 left\n0001 left\n0002 right\n";
  const std::string bin_dir = fs::path(MOT3D_BINARY).parent_path().string();
  const std::string run = "DATA='" + data + "' CLASSES=Car FOLDS='" + dir + "/groups.txt' '" MOT3D_SOURCE_DIR
                          "/bench/crossval.sh' -b '" + bin_dir + "' 'a=@" + dir + "/a' 'b=@" + dir + "/b'";
  const std::string log = dir + "/table.md";
  ASSERT_EQ(mot3d::test::run_shell(run, log), 0) << mot3d::test::slurp(log);
  const std::string table = mot3d::test::slurp(log);
  EXPECT_EQ(table.rfind("Leave-one-group-out on ", 0), 0u) << table;
  const auto a = row_of(table, "a"), b = row_of(table, "b");
  ASSERT_EQ(a.size(), 20u) << table;
  ASSERT_EQ(b.size(), 20u) << table;
  EXPECT_EQ(a[2], "2");  // two folds, not three
  // a: "left" perfect (both sequences at once), "right" 0; b the reverse.
  EXPECT_EQ(b[16], "1–1");
  EXPECT_EQ(b[5], "0.00");  // worst fold
  EXPECT_EQ(a[5], "0.00");

  // A sequence that is in no group is refused, naming it.
  std::ofstream(dir + "/groups.txt") << "0000 left\n0002 right\n";
  ASSERT_EQ(mot3d::test::run_shell(run, log), 1);
  EXPECT_NE(mot3d::test::slurp(log).find("sequence 0001 is in 0 groups"), std::string::npos) << mot3d::test::slurp(log);
  fs::remove_all(dir);
}
