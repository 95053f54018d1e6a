#include "mot3d/shard.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <set>
#include <stdexcept>

namespace mot3d {
namespace {

TEST(Shard, ParsesPartAndCount) {
  const Shard s = parse_shard("2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  EXPECT_EQ(s.text(), "2/5");
  EXPECT_TRUE(parse_shard("0/1").whole());
}

TEST(Shard, RefusesMalformedOrOutOfRange) {
  for (const char* bad : {"", "3", "/4", "1/", "a/2", "-1/2", "2/2", "5/3", "0/0", "1.5/3", "0/1000000", " 1/2"}) {
    try {
      parse_shard(bad, "--shard");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--shard"), std::string::npos) << e.what();
    }
  }
}

TEST(Shard, MessageQuotesAtMostFortyCharactersOfTheInput) {
  const std::string huge(100000, '7');
  try {
    parse_shard(huge);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_LT(std::string(e.what()).size(), 160u);
  }
}

// The parts together hold every item exactly once, whatever N.
TEST(Shard, PartsCoverEveryItemOnce) {
  std::vector<int> items(37);
  std::iota(items.begin(), items.end(), 0);
  for (std::size_t n : {1u, 2u, 3u, 7u, 37u, 50u}) {
    std::multiset<int> seen;
    for (std::size_t i = 0; i < n; ++i)
      for (int v : items_of_shard(items, Shard{i, n})) seen.insert(v);
    ASSERT_EQ(seen.size(), items.size()) << n;
    for (int v : items) EXPECT_EQ(seen.count(v), 1u) << "item " << v << " with " << n << " parts";
  }
}

TEST(Shard, PartsAreBalancedAndKeepOrder) {
  std::vector<int> items(10);
  std::iota(items.begin(), items.end(), 0);
  const auto p1 = items_of_shard(items, Shard{1, 3});
  EXPECT_EQ(p1, (std::vector<int>{1, 4, 7}));
  EXPECT_EQ(items_of_shard(items, Shard{0, 3}).size(), 4u);
}

}  // namespace
}  // namespace mot3d
