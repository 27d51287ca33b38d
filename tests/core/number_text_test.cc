#include "tauwalk/core/number_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace tauwalk {
namespace {

TEST(NumberTextTest, WritesTheShortestTextThatReadsBackExactly) {
  EXPECT_EQ(FormatNumber(0.2), "0.2");
  EXPECT_EQ(FormatNumber(8.0), "8");
  EXPECT_EQ(FormatNumber(-0.5), "-0.5");
  EXPECT_EQ(FormatNumber(1e-9), "1e-09");
  EXPECT_EQ(FormatNumber(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(FormatNumber(-2.2250738585072014e-308), "-2.2250738585072014e-308");
}

TEST(NumberTextTest, NamesNonFiniteValues) {
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(FormatNumber(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(FormatNumber(std::nan("")), "nan");
}

TEST(NumberTextTest, WritesPointsAsXThenZ) {
  EXPECT_EQ(FormatPoint(Vec2(3.0, -0.25)), "[3, -0.25]");
}

TEST(NumberTextTest, RoundsMetresToTheMillimetre) {
  EXPECT_EQ(FormatMetres(3.2504), "3.25 m");
  EXPECT_EQ(FormatMetres(0.0006), "0.001 m");
  EXPECT_EQ(FormatMetres(12.0), "12 m");
}

}  // namespace
}  // namespace tauwalk
