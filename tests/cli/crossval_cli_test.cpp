// `mot3d crossval` on hand-made datasets (result folders whose per-fold sAMOTA is known, and
// tracker candidates on three one-car sequences), sharded runs merged back, refusals, and on
// the KITTI train split the numbers the earlier bash protocol (bench/crossval.sh) gave.
#include "mot3d/io/kitti.hpp"
#include "run_binary.hpp"
#include "shared_data.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;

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

// The detections of the car (AB3DMOT's comma format), with a small wobble per sequence.
void write_detections(const std::string& dir, const std::string& seq, int k) {
  fs::create_directories(dir);
  std::ofstream f(dir + "/" + seq + ".txt");
  for (int i = 0; i < kFrames; ++i) {
    if ((i + k) % 4 == 3) continue;  // a missed frame now and then
    const double x = 0.5 * i + 0.05 * ((i * (k + 1)) % 3 - 1);
    f << i << ",2,500,150,560,250," << 5 + 0.3 * k << ",1.5,1.6,3.9," << x << ",1.6,20,0,0\n";
  }
}

// The table's cells of the row `| CELL | ... | label | ...`, trimmed; empty if there is none.
std::vector<std::string> row_of(const std::string& table, const std::string& cell, const std::string& label) {
  std::istringstream in(table);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream cs(line);
    for (std::string c; std::getline(cs, c, '|');) {
      const auto b = c.find_first_not_of(' '), e = c.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : c.substr(b, e - b + 1));
    }
    if (cells.size() > 3 && cells[1] == cell && cells[3] == label) return cells;
  }
  return {};
}

const json* candidate(const json& report, const std::string& label) {
  for (const auto& c : report.at("candidates"))
    if (c.at("label") == label) return &c;
  return nullptr;
}

}  // namespace

// Three folds, each one car in 10 frames; P is the sAMOTA of a fold with the car reported
// exactly, 0 of one with nothing reported. The first candidate has P, P, 0.
TEST(CrossvalCli, PairedRecordAndBootstrapIntervalOfKnownFolds) {
  const std::string dir = mot3d::test::temp_dir("crossval_cli"), data = dir + "/data";
  const std::vector<std::string> seqs{"0000", "0001", "0002"};
  for (const auto& s : seqs) write_sequence(data + "/label_02", s, true, std::nullopt);
  const std::vector<std::pair<std::string, std::vector<bool>>> results{
      {"a", {true, true, false}},   // base: P, P, 0
      {"same", {true, true, false}},
      {"swap", {true, false, true}},  // P, 0, P: differences 0, -P, +P
      {"all", {true, true, true}},    // P, P, P: differences 0, 0, +P
      {"none", {false, false, false}}};
  std::string args;
  for (const auto& [name, on] : results) {
    for (std::size_t k = 0; k < seqs.size(); ++k) write_sequence(dir + "/" + name, seqs[k], on[k], 0.9);
    args += " --candidate '" + name + "=@" + dir + "/" + name + "'";
  }
  const std::string log = dir + "/table.md";
  ASSERT_EQ(mot3d::test::run_mot3d("crossval --data '" + data + "' --cells Car@0.25" + args + " --output '" + dir +
                                       "/report.json'",
                                   log),
            0)
      << mot3d::test::slurp(log);
  const std::string table = mot3d::test::slurp(log);
  const auto a = row_of(table, "Car@0.25", "a");
  ASSERT_EQ(a.size(), 23u) << table;
  EXPECT_EQ(a[2], "3");  // folds
  EXPECT_EQ(a[17], "—");
  EXPECT_EQ(a[18], "—");
  const double p = std::stod(row_of(table, "Car@0.25", "all")[4]);
  ASSERT_GT(p, 1.0) << table;
  EXPECT_NEAR(std::stod(a[4]), 2 * p / 3, 0.01);
  EXPECT_EQ(row_of(table, "Car@0.25", "same")[17], "0–0");
  EXPECT_EQ(row_of(table, "Car@0.25", "same")[18], "+0.00 [+0.00, +0.00]");
  char expect[64];
  std::snprintf(expect, sizeof expect, "+0.00 [%+.2f, %+.2f]", -p, p);
  EXPECT_EQ(row_of(table, "Car@0.25", "swap")[17], "1–1");
  EXPECT_EQ(row_of(table, "Car@0.25", "swap")[18], expect) << table;
  std::snprintf(expect, sizeof expect, "%+.2f [+0.00, %+.2f]", p / 3, p);
  EXPECT_EQ(row_of(table, "Car@0.25", "all")[17], "1–0");
  EXPECT_EQ(row_of(table, "Car@0.25", "all")[18], expect) << table;
  std::snprintf(expect, sizeof expect, "%+.2f [%+.2f, +0.00]", -2 * p / 3, -p);
  EXPECT_EQ(row_of(table, "Car@0.25", "none")[17], "0–2");
  EXPECT_EQ(row_of(table, "Car@0.25", "none")[18], expect) << table;
  // With one cell, the averaged difference is that cell's; "all"'s interval reaches 0.
  const json report = json::parse(mot3d::test::slurp(dir + "/report.json"));
  const json* all = candidate(report, "all");
  ASSERT_NE(all, nullptr);
  EXPECT_FALSE(all->at("admitted").get<bool>());
  EXPECT_NEAR(all->at("averaged_difference").at("mean_difference").get<double>(), p / 3, 1e-9);
  EXPECT_NE(all->at("why").get<std::string>().find("reaches 0"), std::string::npos);
  EXPECT_FALSE(candidate(report, "none")->at("admitted").get<bool>());
  EXPECT_EQ(candidate(report, "a")->count("admitted"), 0u);  // the base
  // The selected row: on every fold the candidate best on the other two.
  ASSERT_EQ(report.at("selected").size(), 1u);
  EXPECT_EQ(report.at("selected")[0].at("picks").size(), 3u);
  fs::remove_all(dir);
}

// --groups: each group of sequences is one fold, held out and scored together.
TEST(CrossvalCli, GroupsOfSequencesAreFolds) {
  const std::string dir = mot3d::test::temp_dir("crossval_cli_groups"), data = dir + "/data";
  const std::vector<std::string> seqs{"0000", "0001", "0002"};
  for (const auto& s : seqs) {
    write_sequence(data + "/label_02", s, true, std::nullopt);
    write_sequence(dir + "/a", s, s != "0002", 0.9);  // the car on 0000 and 0001 only
    write_sequence(dir + "/b", s, s == "0002", 0.9);  // on 0002 only
  }
  std::ofstream(dir + "/groups.txt") << "# sequence group\n0000 left\n0001 left\n0002 right\n";
  const std::string run = "crossval --data '" + data + "' --cells Car@0.25 --groups '" + dir + "/groups.txt' --candidate 'a=@" +
                          dir + "/a' --candidate 'b=@" + dir + "/b'";
  const std::string log = dir + "/table.md";
  ASSERT_EQ(mot3d::test::run_mot3d(run, log), 0) << mot3d::test::slurp(log);
  const std::string table = mot3d::test::slurp(log);
  EXPECT_NE(table.find("Leave-one-group-out, 2 folds"), std::string::npos) << table;
  const auto a = row_of(table, "Car@0.25", "a"), b = row_of(table, "Car@0.25", "b");
  ASSERT_EQ(a.size(), 23u) << table;
  ASSERT_EQ(b.size(), 23u) << table;
  EXPECT_EQ(a[2], "2");
  EXPECT_EQ(b[17], "1–1");
  EXPECT_EQ(b[5], "0.00");
  EXPECT_EQ(a[5], "0.00");

  std::ofstream(dir + "/groups.txt") << "0000 left\n0002 right\n";
  ASSERT_EQ(mot3d::test::run_mot3d(run, log), 1);
  EXPECT_NE(mot3d::test::slurp(log).find("groups.txt:0: sequence 0001 is in 0 groups"), std::string::npos)
      << mot3d::test::slurp(log);
  fs::remove_all(dir);
}

// Tracker candidates (a preset, a --set override, a --grid) and a result folder: the report of
// one run equals, byte for byte, the merge of its shards in any number of parts; a merge with a
// part missing, twice, or from another run is refused.
TEST(CrossvalCli, ShardsMergeIntoTheSingleRunsReport) {
  const std::string dir = mot3d::test::temp_dir("crossval_cli_shards"), data = dir + "/data";
  const std::vector<std::string> seqs{"0000", "0001", "0002"};
  for (std::size_t k = 0; k < seqs.size(); ++k) {
    write_sequence(data + "/label_02", seqs[k], true, std::nullopt);
    write_detections(data + "/detection/sim_Car", seqs[k], static_cast<int>(k));
    write_sequence(dir + "/folder", seqs[k], k != 1, 0.9);
  }
  const std::string common = "crossval --data '" + data + "' --candidate k=preset:kitti --candidate "
                             "'s=preset:seed;classes.all.beta=3' --candidate 'f=@" + dir + "/folder' "
                             "--grid classes.Car.beta=2,4 --jobs 2";
  std::string log = dir + "/log";
  ASSERT_EQ(mot3d::test::run_mot3d(common + " --output '" + dir + "/single.json'", log), 0) << mot3d::test::slurp(log);
  const std::string single = mot3d::test::slurp(dir + "/single.json");
  const json report = json::parse(single);
  ASSERT_EQ(report.at("candidates").size(), 5u);  // k, s, f and two grid points
  EXPECT_EQ(report.at("candidates")[3].at("label"), "classes.Car.beta=2");
  EXPECT_EQ(report.at("candidates")[0].at("cells").size(), 7u);
  EXPECT_EQ(report.at("base"), "k");

  for (int n : {1, 2, 4, 16}) {
    const std::string parts = dir + "/parts" + std::to_string(n);
    for (int i = 0; i < n; ++i)
      ASSERT_EQ(mot3d::test::run_mot3d(common + " --shard " + std::to_string(i) + "/" + std::to_string(n) + " --output '" +
                                           parts + "'",
                                       log),
                0)
          << mot3d::test::slurp(log);
    ASSERT_EQ(mot3d::test::run_mot3d("crossval --merge '" + parts + "' --output '" + dir + "/merged.json' --quiet", log), 0)
        << mot3d::test::slurp(log);
    EXPECT_EQ(mot3d::test::slurp(dir + "/merged.json"), single) << n << " shards";
  }
  // One part missing.
  const std::string p4 = dir + "/parts4";
  fs::rename(p4 + "/crossval-part-2-of-4.json", dir + "/spare.json");
  ASSERT_EQ(mot3d::test::run_mot3d("crossval --merge '" + p4 + "' --output '" + dir + "/bad.json'", log), 1);
  EXPECT_NE(mot3d::test::slurp(log).find("1 of 4 parts missing: 2/4"), std::string::npos) << mot3d::test::slurp(log);
  // The same part twice.
  ASSERT_EQ(mot3d::test::run_mot3d("crossval --merge '" + p4 + "' '" + dir + "/spare.json' '" + dir +
                                       "/spare.json' --output '" + dir + "/bad.json'",
                                   log),
            1);
  EXPECT_NE(mot3d::test::slurp(log).find("shard 2/4 given twice"), std::string::npos) << mot3d::test::slurp(log);
  // A part of another run (another bootstrap seed).
  ASSERT_EQ(mot3d::test::run_mot3d(common + " --seed 2 --shard 2/4 --output '" + dir + "/other'", log), 0);
  ASSERT_EQ(mot3d::test::run_mot3d("crossval --merge '" + p4 + "' '" + dir + "/other' --output '" + dir + "/bad.json'", log),
            1);
  EXPECT_NE(mot3d::test::slurp(log).find("part of another run"), std::string::npos) << mot3d::test::slurp(log);
  EXPECT_FALSE(fs::exists(dir + "/bad.json"));
  fs::remove_all(dir);
}

TEST(CrossvalCli, BadArgumentsAreRefusedByName) {
  const std::string dir = mot3d::test::temp_dir("crossval_cli_bad"), data = dir + "/data";
  write_sequence(data + "/label_02", "0000", true, std::nullopt);
  write_sequence(dir + "/a", "0000", true, 0.9);
  const std::string base = "crossval --data '" + data + "' --candidate 'a=@" + dir + "/a' ";
  const std::string log = dir + "/log";
  auto refused = [&](const std::string& args, const std::string& words) {
    EXPECT_NE(mot3d::test::run_mot3d(args, log), 0) << args;
    EXPECT_NE(mot3d::test::slurp(log).find(words), std::string::npos) << mot3d::test::slurp(log);
  };
  refused(base + "--cells Car@2", "--cells: 'Car@2'");
  refused(base + "--base nobody", "--base 'nobody'");
  refused(base + "--candidate 'a=@" + dir + "/a'", "label 'a' given twice");
  refused(base + "--candidate 'b=@" + dir + "/missing'", "no such folder");
  refused(base + "--grid classes.Car.beta=2", "--grid: the base 'a' is a result folder");
  refused(base + "--shard 3/2 --output '" + dir + "/p'", "--shard");
  refused(base + "--candidate t=preset:kitti", "--detections is required");
  refused("crossval --merge '" + dir + "/nothing' --output x.json", "--merge: '" + dir + "/nothing' not found");
  fs::remove_all(dir);
}

// The KITTI train split, IoU 0.25: every number that bench/crossval.sh gave (bench/RESULTS.md
// before `mot3d crossval`) except the bootstrap intervals, which came from awk's generator.
// `kitti` is the preset as it was then: `seed` with the detector's 2D boxes.
TEST(CrossvalCli, ReproducesTheBashProtocolOnKittiTrain) {
  MOT3D_REQUIRE_SHARED("data/kitti/detection");
  MOT3D_REQUIRE_SHARED("reference/kitti_train/tracks/ab3dmot");
  const std::string dir = mot3d::test::temp_dir("crossval_cli_kitti");
  const std::string log = dir + "/log";
  ASSERT_EQ(mot3d::test::run_mot3d("crossval --data '" + mot3d::test::shared_path("data/kitti") +
                                       "' --cells Car@0.25,Pedestrian@0.25,Cyclist@0.25 --candidate "
                                       "'kitti=preset:seed;output.image_box=detection' --candidate seed=preset:seed --candidate ground=preset:ground --candidate 'ab3dmot=@" +
                                       mot3d::test::shared_path("reference/kitti_train/tracks/ab3dmot") + "' --output '" +
                                       dir + "/r.json' --quiet",
                                   log),
            0)
      << mot3d::test::slurp(log);
  const json r = json::parse(mot3d::test::slurp(dir + "/r.json"));
  struct Row {
    const char* label;
    int cell, folds;
    double samota[3], mota[3], ids_mean, ids_worst, hota[3];
    int won, lost;
    double delta, pooled_samota, pooled_mota;
  };
  // bench/RESULTS.md at bcbd628 (mean, worst, spread).
  const Row rows[] = {
      {"kitti", 0, 9, {80.97, 41.78, 57.35}, {78.76, 43.40, 46.72}, 0.22, 1, {58.23, 33.91, 32.14}, 0, 0, 0, 85.30, 78.08},
      {"seed", 0, 9, {80.88, 41.79, 57.34}, {78.61, 43.60, 46.22}, 0.22, 1, {58.01, 33.90, 32.14}, 1, 7, -0.10, 85.23, 77.87},
      {"ground", 0, 9, {81.43, 44.23, 53.74}, {78.94, 43.30, 47.42}, 1.22, 4, {59.65, 41.81, 24.35}, 6, 3, 0.46, 87.31, 78.79},
      {"ab3dmot", 0, 9, {80.87, 49.68, 46.66}, {77.75, 43.90, 43.82}, 0.00, 0, {59.28, 42.56, 24.79}, 6, 3, -0.11, 87.75, 78.33},
      {"kitti", 1, 7, {23.00, 0.00, 77.41}, {-87.50, -757.14, 837.27}, 0.00, 0, {22.36, 8.78, 33.37}, 0, 0, 0, 61.70, 60.74},
      {"seed", 1, 7, {22.93, 0.00, 77.41}, {-87.57, -757.14, 837.27}, 0.00, 0, {22.34, 8.78, 33.43}, 0, 1, -0.07, 61.67, 60.82},
      {"ground", 1, 7, {21.16, 0.00, 77.39}, {-87.42, -607.14, 687.27}, 1.00, 7, {20.75, 3.10, 37.97}, 1, 3, -1.84, 62.29, 60.29},
      {"ab3dmot", 1, 7, {24.65, 0.00, 82.04}, {-2292.92, -8617.86, 8707.34}, 2.71, 17, {13.44, 2.13, 38.83}, 3, 3, 1.65, 57.30, 59.61},
      {"kitti", 2, 5, {48.46, 0.00, 99.98}, {54.35, 10.87, 88.48}, 0.20, 1, {33.83, 8.84, 47.39}, 0, 0, 0, 58.53, 40.31},
      {"seed", 2, 5, {48.23, 0.00, 99.98}, {53.84, 10.87, 88.48}, 0.20, 1, {33.69, 8.84, 47.88}, 0, 2, -0.23, 57.91, 39.73},
      {"ground", 2, 5, {48.71, 0.00, 99.98}, {58.36, 13.77, 85.58}, 0.20, 1, {36.67, 9.51, 57.78}, 2, 1, 0.25, 56.66, 42.66},
      {"ab3dmot", 2, 5, {67.29, 10.06, 89.94}, {59.36, 18.84, 81.16}, 0.00, 0, {37.36, 11.62, 52.85}, 3, 2, 18.83, 53.10, 34.83},
  };
  for (const Row& w : rows) {
    SCOPED_TRACE(std::string(w.label) + " cell " + std::to_string(w.cell));
    const json* c = candidate(r, w.label);
    ASSERT_NE(c, nullptr);
    const json& cell = c->at("cells")[static_cast<std::size_t>(w.cell)];
    EXPECT_EQ(cell.at("folds").size(), static_cast<std::size_t>(w.folds));
    const char* keys[] = {"mean", "worst", "spread"};
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(cell.at("sAMOTA").at(keys[i]).get<double>(), w.samota[i], 0.005) << "sAMOTA " << keys[i];
      EXPECT_NEAR(cell.at("MOTA").at(keys[i]).get<double>(), w.mota[i], 0.005) << "MOTA " << keys[i];
      EXPECT_NEAR(cell.at("HOTA").at(keys[i]).get<double>(), w.hota[i], 0.005) << "HOTA " << keys[i];
    }
    EXPECT_NEAR(cell.at("IDS").at("mean").get<double>(), w.ids_mean, 0.005);
    EXPECT_NEAR(cell.at("IDS").at("worst").get<double>(), w.ids_worst, 0.005);
    EXPECT_NEAR(cell.at("pooled").at("sAMOTA").get<double>(), w.pooled_samota, 0.005);
    EXPECT_NEAR(cell.at("pooled").at("MOTA").get<double>(), w.pooled_mota, 0.005);
    if (std::string(w.label) != "kitti") {
      const json& v = cell.at("versus_base").at("sAMOTA");
      EXPECT_EQ(v.at("won").get<int>(), w.won);
      EXPECT_EQ(v.at("lost").get<int>(), w.lost);
      EXPECT_NEAR(v.at("mean_difference").get<double>(), w.delta, 0.005);
    }
  }
  // The selected rows: Car picks ab3dmot 6 times and ground 3 times, 81.29 / pooled 87.13;
  // Pedestrian 21.25 / 60.90; Cyclist kitti on every fold, 48.46 / 58.53.
  const double sel[3][2] = {{81.29, 87.13}, {21.25, 60.90}, {48.46, 58.53}};
  for (int i = 0; i < 3; ++i) {
    const json& s = r.at("selected")[static_cast<std::size_t>(i)];
    EXPECT_NEAR(s.at("sAMOTA").at("mean").get<double>(), sel[i][0], 0.005) << i;
    EXPECT_NEAR(s.at("pooled").at("sAMOTA").get<double>(), sel[i][1], 0.005) << i;
  }
  int ab = 0;
  for (const auto& p : r.at("selected")[0].at("picks")) ab += p == "ab3dmot";
  EXPECT_EQ(ab, 6);
  fs::remove_all(dir);
}
