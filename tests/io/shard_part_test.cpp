// Part folders of a sharded run: the manifest written with the part, read back, and the
// checks that make `mot3d merge` refuse parts that do not belong together.
#include "mot3d/io/errors.hpp"
#include "mot3d/io/output_run.hpp"
#include "mot3d/io/shard_part.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using mot3d::Shard;
using mot3d::io::PartManifest;

namespace {

const std::vector<std::string> kItems = {"0000", "0001", "0002", "0003", "0004"};

// Writes part `index` of `count` into root/name: one file per item, through an OutputRun.
std::string write_part(const std::string& root, const std::string& name, std::size_t index, std::size_t count,
                       const std::string& command = "track", const std::string& fingerprint = "f00d") {
  const std::string folder = root + "/" + name;
  mot3d::io::OutputRun run(folder);
  PartManifest m;
  m.command = command;
  m.shard = Shard{index, count};
  m.items = kItems;
  m.part_items = mot3d::items_of_shard(kItems, m.shard);
  m.fingerprint = fingerprint;
  for (const auto& item : m.part_items) std::ofstream(run.path(item + ".txt")) << item << "\n";
  mot3d::io::commit_part(run, m);
  return folder;
}

std::string error_of(const std::vector<std::string>& folders, const std::string& out) {
  try {
    mot3d::io::merge_part_files(folders, out);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ShardPart, ManifestListsTheFilesAndReadsBack) {
  const std::string root = mot3d::test::temp_dir("shard_manifest");
  const std::string p = write_part(root, "p1", 1, 2);
  const PartManifest m = mot3d::io::read_part_manifest(p);
  EXPECT_EQ(m.command, "track");
  EXPECT_EQ(m.shard.text(), "1/2");
  EXPECT_EQ(m.items, kItems);
  EXPECT_EQ(m.part_items, (std::vector<std::string>{"0001", "0003"}));
  EXPECT_EQ(m.files, (std::vector<std::string>{"0001.txt", "0003.txt"}));
  EXPECT_EQ(m.fingerprint, "f00d");
}

TEST(ShardPart, MergeCopiesEveryPartsFilesOnce) {
  const std::string root = mot3d::test::temp_dir("shard_merge");
  const std::string a = write_part(root, "a", 0, 2), b = write_part(root, "b", 1, 2);
  const auto parts = mot3d::io::merge_part_files({b, a}, root + "/out");
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].shard.index, 0u);
  for (const auto& item : kItems) EXPECT_TRUE(fs::exists(root + "/out/" + item + ".txt")) << item;
  EXPECT_FALSE(fs::exists(root + "/out/" + mot3d::io::kPartManifestName));
}

TEST(ShardPart, RefusesPartsThatDoNotBelongTogetherAndWritesNothing) {
  const std::string root = mot3d::test::temp_dir("shard_refuse");
  const std::string a = write_part(root, "a", 0, 3), b = write_part(root, "b", 1, 3), c = write_part(root, "c", 2, 3);
  const std::string out = root + "/out";
  EXPECT_NE(error_of({a, c}, out).find("1 of 3 parts missing (shard 1 of 3)"), std::string::npos) << error_of({a, c}, out);
  EXPECT_NE(error_of({a, b, b, c}, out).find("part 1/3 is given twice"), std::string::npos);
  const std::string other_n = write_part(root, "n", 1, 2);
  EXPECT_NE(error_of({a, other_n, c}, out).find("split the job differently (2 and 3 parts)"), std::string::npos);
  const std::string other_cmd = write_part(root, "d", 1, 3, "detect");
  EXPECT_NE(error_of({a, other_cmd, c}, out).find("different commands (detect, track)"), std::string::npos);
  const std::string other_opts = write_part(root, "o", 1, 3, "track", "beef");
  EXPECT_NE(error_of({a, other_opts, c}, out).find("ran with different options"), std::string::npos);
  fs::create_directories(root + "/unfinished");
  EXPECT_NE(error_of({a, root + "/unfinished", c}, out).find("not a finished part"), std::string::npos);
  EXPECT_NE(error_of({}, out).find("no parts given"), std::string::npos);
  // A listed file that the part lacks: refused before anything is moved into place.
  fs::remove(b + "/0004.txt");
  EXPECT_NE(error_of({a, b, c}, out).find("0004.txt: listed in the part's mot3d-part.json but missing"), std::string::npos)
      << error_of({a, b, c}, out);
  EXPECT_FALSE(fs::exists(out));
}

TEST(ShardPart, DamagedManifestsNameTheFile) {
  const std::string root = mot3d::test::temp_dir("shard_damaged");
  const std::string p = write_part(root, "p", 0, 2);
  const std::string path = p + "/" + mot3d::io::kPartManifestName;
  auto rewrite = [&](const std::string& from, const std::string& to) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(path) << text;
  };
  auto message = [&] {
    try {
      mot3d::io::read_part_manifest(p);
    } catch (const mot3d::io::ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no ParseError");
  };
  rewrite("\"0002.txt\"", "\"../escape.txt\"");  // a file outside the part
  EXPECT_NE(message().find("mot3d-part.json:1: bad file name '../escape.txt'"), std::string::npos) << message();
  rewrite("\"../escape.txt\"", "\"0002.txt\"");
  rewrite("\"0/2\"", "\"1/2\"");  // its items are not those of the shard it claims
  EXPECT_NE(message().find("'part_items' are not the items of shard 1/2"), std::string::npos) << message();
  std::ofstream(path) << "{ not json";
  EXPECT_NE(message().find("mot3d-part.json:1: not JSON"), std::string::npos) << message();
}

TEST(ShardPart, FingerprintSeparatesKeysFromValues) {
  using mot3d::io::options_fingerprint;
  EXPECT_EQ(options_fingerprint({{"--a", "1"}}), options_fingerprint({{"--a", "1"}}));
  EXPECT_NE(options_fingerprint({{"--a", "1"}}), options_fingerprint({{"--a", "2"}}));
  EXPECT_NE(options_fingerprint({{"--ab", "c"}}), options_fingerprint({{"--a", "bc"}}));
  EXPECT_EQ(options_fingerprint({}).size(), 16u);
}
