#include "tauwalk/eval/realism.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace tauwalk::eval {
namespace {

const RealismRow& RowOf(const RealismTable& table, const std::string& figure) {
  for (const RealismRow& row : table.rows) {
    if (row.figure == figure) return row;
  }
  ADD_FAILURE() << "no row " << figure;
  return table.rows.front();
}

ActorMetrics Walker() {
  ActorMetrics a;
  a.id = "walker";
  a.gait.speed_mps = 1.35;
  a.gait.cadence_steps_per_min = 130.0;  // Above 117 ± 9.
  a.gait.step_length_median_m = 0.735;
  a.gait.stance_fraction = 0.612;
  a.gait.double_support_fraction = 0.22;
  return a;
}

TEST(RealismTest, JudgesEachFigureAgainstItsHumanRangeAndNamesTheSource) {
  const RealismTable table = JudgeRealism(Walker(), nullptr, 1.75);
  EXPECT_EQ(table.actor, "walker");
  const RealismRow& speed = RowOf(table, "Walking speed");
  EXPECT_EQ(speed.measured, "1.35 m/s");
  EXPECT_EQ(speed.status, RealismStatus::kWithin);
  EXPECT_EQ(speed.range.reference, "1.27–1.46 m/s");
  EXPECT_EQ(speed.range.source, "§3 Comfortable gait speed (Bohannon 1997)");
  EXPECT_EQ(RowOf(table, "Cadence").status, RealismStatus::kOutside);
  const RealismRow& stance = RowOf(table, "Stance (footsteps)");
  EXPECT_EQ(stance.measured, "61.2 %");  // A fraction shown as a percentage.
  ASSERT_TRUE(stance.value.has_value());
  EXPECT_DOUBLE_EQ(*stance.value, 61.2);
  EXPECT_EQ(RowOf(table, "Step length / body height").measured, "0.420 H");
  EXPECT_EQ(table.OutsideFigures(), (std::vector<std::string>{"Cadence"}));
}

TEST(RealismTest, WhatTheRunDidNotMeasureIsNotApplicable) {
  // Not posed, no crossing, no body height: those rows have nothing to judge.
  const RealismTable table = JudgeRealism(Walker(), nullptr, std::nullopt);
  EXPECT_EQ(RowOf(table, "Step length / body height").status, RealismStatus::kNotApplicable);
  EXPECT_EQ(RowOf(table, "Step length / body height").measured, "-");
  EXPECT_EQ(RowOf(table, "Lead crossing fraction").status, RealismStatus::kNotApplicable);
  EXPECT_EQ(RowOf(table, "Hip peak flexion").status, RealismStatus::kNotApplicable);
  EXPECT_EQ(table.judged, 4);  // Speed, cadence, stance, double support.
  EXPECT_EQ(table.within, 3);
  EXPECT_STREQ(RealismStatusName(RealismStatus::kNotApplicable), "n/a");
}

TEST(RealismTest, AnOpenRangeExcludesItsEnd) {
  AnimationMetrics posed;
  posed.skate_mm.count = 2;
  posed.skate_mm.max = 1.0;  // "< 1 mm".
  EXPECT_EQ(RowOf(JudgeRealism(Walker(), &posed, 1.75), "Foot skate per contact, max").status,
            RealismStatus::kOutside);
  posed.skate_mm.max = 0.99;
  EXPECT_EQ(RowOf(JudgeRealism(Walker(), &posed, 1.75), "Foot skate per contact, max").status,
            RealismStatus::kWithin);
  EXPECT_EQ(RowOf(JudgeRealism(Walker(), &posed, 1.75), "Joints inside obstacles").measured, "0");
}

TEST(RealismTest, FiguresAreJudgedAsTheFilesRoundThem) {
  ActorMetrics a = Walker();
  a.gait.speed_mps = 1.4600004;  // 1.46 in metrics.json: on the range's end.
  EXPECT_EQ(RowOf(JudgeRealism(a, nullptr, 1.75), "Walking speed").status, RealismStatus::kWithin);
}

}  // namespace
}  // namespace tauwalk::eval
