// Whole-text integers (base/integer.h): the number and nothing else, within int.
#include "base/integer.h"

#include <gtest/gtest.h>

#include <climits>

namespace ctl::base {
namespace {

TEST(Integer, ParsesTheWholeText) {
  int v = 0;
  EXPECT_TRUE(parseInt("42", v));
  EXPECT_EQ(v, 42);
  EXPECT_TRUE(parseInt("-17", v));
  EXPECT_EQ(v, -17);
  EXPECT_TRUE(parseInt("2147483647", v));
  EXPECT_EQ(v, INT_MAX);
  EXPECT_TRUE(parseInt("-2147483648", v));
  EXPECT_EQ(v, INT_MIN);
}

TEST(Integer, RefusesAnythingElseAndLeavesTheValue) {
  int v = 5;
  for (const char* bad : {"", "-", "+1", " 1", "1 ", "1x", "0x10", "1.0", "2147483648",
                          "-2147483649", "99999999999999999999"}) {
    EXPECT_FALSE(parseInt(bad, v)) << bad;
    EXPECT_EQ(v, 5) << bad;
  }
}

TEST(Integer, UnsignedTakesNoSign) {
  int v = 0;
  EXPECT_TRUE(parseUnsignedInt("0", v));
  EXPECT_TRUE(parseUnsignedInt("420", v));
  EXPECT_EQ(v, 420);
  EXPECT_FALSE(parseUnsignedInt("-1", v));
  EXPECT_FALSE(parseUnsignedInt("-0", v));
  EXPECT_FALSE(parseUnsignedInt("2147483648", v));
  EXPECT_EQ(v, 420);
}

}  // namespace
}  // namespace ctl::base
