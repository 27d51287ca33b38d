#include "tauwalk/core/range_check.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace tauwalk {
namespace {

TEST(RangeCheckTest, AcceptsValuesInsideTheIntervalAndOnItsClosedBounds) {
  const RangeCheck checks[] = {
      {"a", 0.5, 0.0, 1.0}, {"b", 0.0, 0.0, 1.0}, {"c", 1.0, 0.0, 1.0}, {"d", 1.0, 0.0, 1.0, true}};
  std::vector<Error> errors;
  CheckRanges(checks, RangeText::kShortest, errors);
  EXPECT_TRUE(errors.empty());
}

TEST(RangeCheckTest, NamesEachFieldOutOfRangeInTableOrder) {
  const RangeCheck checks[] = {{"agent_radius", 7.0, 0.01, 5.0, false, " m"},
                               {"ok", 1.0, 0.0, 2.0},
                               {"build_threads", -1.0, 0.0, 256.0}};
  std::vector<Error> errors;
  CheckRanges(checks, RangeText::kShortest, errors);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].code, ErrorCode::kInvalidValue);
  EXPECT_EQ(errors[0].path, "agent_radius");
  EXPECT_EQ(errors[0].message, "expected a value in [0.01, 5] m, got 7");
  EXPECT_EQ(errors[1].path, "build_threads");
  EXPECT_EQ(errors[1].message, "expected a value in [0, 256], got -1");
}

TEST(RangeCheckTest, AnOpenLowerBoundIsItselfOutOfRange) {
  const RangeCheck checks[] = {{"dt_s", 0.0, 0.0, 0.1, true}};
  std::vector<Error> errors;
  CheckRanges(checks, RangeText::kFixed, errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message, "expected a value in (0.000000, 0.100000], got 0.000000");
}

TEST(RangeCheckTest, RejectsNonFiniteValues) {
  const double inf = std::numeric_limits<double>::infinity();
  const RangeCheck checks[] = {{"x", inf, 0.0, inf},
                               {"y", std::numeric_limits<double>::quiet_NaN(), 0.0, 1.0}};
  std::vector<Error> errors;
  CheckRanges(checks, RangeText::kShortest, errors);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].message, "expected a value in [0, inf], got inf");
  EXPECT_EQ(errors[1].message, "expected a value in [0, 1], got nan");
}

}  // namespace
}  // namespace tauwalk
