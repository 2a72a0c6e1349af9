#include "cottl/base/text.hpp"

#include <gtest/gtest.h>

namespace cottl {
namespace {

TEST(Text, SplitKeepsEmptyFields) {
  const auto parts = split("a;;b;", ';');
  ASSERT_EQ(parts.size(), 4u);
  EXPECT_EQ(parts[0], "a");
  EXPECT_EQ(parts[1], "");
  EXPECT_EQ(parts[2], "b");
  EXPECT_EQ(parts[3], "");
}

TEST(Text, Trim) {
  EXPECT_EQ(trim("  a b \r\n"), "a b");
  EXPECT_EQ(trim(" \t "), "");
}

TEST(Text, Utf8Validation) {
  std::size_t bad = 0;
  EXPECT_TRUE(valid_utf8("caf\xC3\xA9 \xE2\x96\xA1"));
  EXPECT_FALSE(valid_utf8("ab\xFF", &bad));
  EXPECT_EQ(bad, 2u);
  EXPECT_FALSE(valid_utf8("\xC0\x80", &bad));  // overlong NUL
  EXPECT_FALSE(valid_utf8("\xE2\x96", &bad));  // truncated
}

TEST(Text, PrintableEscapesBinary) {
  EXPECT_EQ(printable("a\x01z"), "a\\x01z");
  EXPECT_EQ(printable("ab\xFF"), "ab\\xFF");
  EXPECT_EQ(printable("abcdef", 3), "abc...");
}

}  // namespace
}  // namespace cottl
