// Values quoted in error messages stay one short line whatever the input.
#include "mot3d/strings.hpp"

#include <gtest/gtest.h>

using namespace mot3d;

TEST(QuotedValue, ShortValuesWholeLongOnesCutWithTheirLength) {
  EXPECT_EQ(quoted_value("abc"), "'abc'");
  EXPECT_EQ(quoted_value(std::string(80, 'x')), "'" + std::string(80, 'x') + "'");
  EXPECT_EQ(quoted_value(std::string(16777216, 'a')), "'" + std::string(80, 'a') + "...' (16777216 characters)");
  EXPECT_EQ(quoted_value("abcdef", 3), "'abc...' (6 characters)");
}

TEST(QuotedValue, ControlBytesAreEscapedSoAMessageStaysOneLine) {
  EXPECT_EQ(quoted_value(std::string("a\nb\tc\r\x01\x7f", 8)), "'a\\nb\\tc\\r\\x01\\x7f'");
  EXPECT_EQ(quoted_value("h\xc3\xa9"), "'h\xc3\xa9'") << "UTF-8 is kept";
}

TEST(BoundedMessage, CutAtItsBoundWithTheLength) {
  EXPECT_EQ(bounded_message("short"), "short");
  EXPECT_EQ(bounded_message(std::string(1000, 'm'), 10), "mmmmmmmmmm... (1000 characters)");
}
