// The table of `mot3d eval --each-sequence` built from its one-sequence reports: the row of
// each sequence and class, "-" for an undefined MOTA, and reports that are not one
// sequence's refused.
#include "mot3d/io/errors.hpp"
#include "mot3d/io/eval_sequence_table.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace {

// A report of `mot3d eval --json` with the keys the table reads; MOTA "null" is undefined.
std::string report(const std::string& sequence, const std::string& mota) {
  const std::string seq = R"({"sequence": ")" + sequence + R"(", "MOTA": )" + mota +
                          R"(, "MOTP": 0.75, "Recall": 0.5, "IDS": 3, "hota": {"HOTA": 0.4, "DetA": 0.3, "AssA": 0.6}})";
  return R"({"classes": [{"class": "car", "sAMOTA": 0.9, "AMOTA": -12.25, "HOTA": 0.45, "recall_points": [],
             "hota": {"alpha": [], "HOTA_alpha": [], "DetA_alpha": [], "AssA_alpha": []}, "per_sequence": [)" +
         seq + "]}]}";
}

}  // namespace

TEST(EvalSequenceTable, RowPerSequenceAndClassInListOrder) {
  const std::string dir = mot3d::test::temp_dir("eval_sequence_table");
  std::ofstream(dir + "/0003.json") << report("0003", "0.125");
  std::ofstream(dir + "/0001.json") << report("0001", "null");
  const std::string t = mot3d::io::eval_sequence_table(dir, {"0003", "0001"});
  const std::string row3 = "0003       car          0.9000 -12.2500   0.1250   0.7500   0.4500   0.3000   0.6000   0.5000      3\n";
  const std::string row1 = "0001       car          0.9000 -12.2500        -   0.7500   0.4500   0.3000   0.6000   0.5000      3\n";
  ASSERT_NE(t.find(row3), std::string::npos) << t;
  ASSERT_NE(t.find(row1), std::string::npos) << t;
  EXPECT_LT(t.find(row3), t.find(row1));
  EXPECT_NE(t.find("sequence   class        sAMOTA    AMOTA     MOTA"), std::string::npos) << t;
}

TEST(EvalSequenceTable, RefusesMissingAndForeignReports) {
  const std::string dir = mot3d::test::temp_dir("eval_sequence_table_bad");
  std::ofstream(dir + "/0000.json") << report("0001", "0.5");  // the report of another sequence
  EXPECT_THROW(mot3d::io::eval_sequence_table(dir, {"0000"}), mot3d::io::ParseError);
  EXPECT_THROW(mot3d::io::eval_sequence_table(dir, {"0002"}), mot3d::io::ParseError);  // no 0002.json
  try {
    mot3d::io::eval_sequence_table(dir, {"0000"});
  } catch (const mot3d::io::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("0000.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not the report of sequence 0000 alone"), std::string::npos) << e.what();
  }
}
