#include "cottl/base/error.hpp"

#include <gtest/gtest.h>

namespace cottl {
namespace {

result<int> half(int x) {
  if (x % 2 != 0) return fail(errc::invalid_input, "odd", "x");
  return x / 2;
}

result<int> quarter(int x) {
  COTTL_ASSIGN_OR_RETURN(const int h, half(x));
  COTTL_ASSIGN_OR_RETURN(const int q, half(h));
  return q;
}

TEST(Error, PropagatesThroughMacros) {
  EXPECT_EQ(quarter(8).value(), 2);
  const auto r = quarter(6);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, errc::invalid_input);
  EXPECT_EQ(r.error().what(), "x: odd");
}

TEST(Error, CodeNames) {
  EXPECT_STREQ(to_string(errc::parse), "parse");
  EXPECT_STREQ(to_string(errc::limit_exceeded), "limit_exceeded");
}

}  // namespace
}  // namespace cottl
