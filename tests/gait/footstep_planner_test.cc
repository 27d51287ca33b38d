#include "tauwalk/gait/footstep_planner.h"

#include <gtest/gtest.h>

#include <vector>

namespace tauwalk::gait {
namespace {

constexpr double kStep = 0.726;  // A 1.75 m adult at 1.35 m/s.
constexpr double kHeel = 0.126;
constexpr double kToe = 0.140;
constexpr double kFractionTolerance = 1e-6;

PlannerContext Context(const std::vector<Hurdle>& keep_out) {
  PlannerContext c;
  c.normal_step = kStep;
  c.previous_steps[0] = kStep;
  c.previous_steps[1] = kStep;
  c.heel = kHeel;
  c.toe = kToe;
  c.keep_out = keep_out;
  return c;
}

Hurdle HurdleAt(double near, double depth) {
  const double middle = near + 0.5 * depth;
  return {ObstacleId(0), near, near + depth, {middle, middle}};
}

// Footfall positions of a plan: 0, then the running sum of its steps.
std::vector<double> Positions(const PlannerContext& c, const CrossingPlan& plan) {
  std::vector<double> p{-c.previous_steps[0] - c.previous_steps[1], -c.previous_steps[0], 0.0};
  for (int i = 0; i < plan.step_count; ++i)
    p.push_back(p.back() + plan.steps[static_cast<std::size_t>(i)]);
  return p;  // p[n + 2] is footfall n
}

void ExpectCrossesAsPlanned(const PlannerContext& c, const Hurdle& h, const CrossingPlan& plan,
                            const GaitConfig& g) {
  ASSERT_TRUE(plan.feasible);
  const std::vector<double> p = Positions(c, plan);
  const auto at = [&](int n) { return p[static_cast<std::size_t>(n + 2)]; };
  const int m = plan.lead_landing;
  EXPECT_NEAR((h.middle[m & 1] - at(m - 2)) / (at(m) - at(m - 2)), plan.lead_fraction,
              kFractionTolerance);
  EXPECT_NEAR((h.middle[(m + 1) & 1] - at(m - 1)) / (at(m + 1) - at(m - 1)), plan.trail_fraction,
              kFractionTolerance);
  EXPECT_LE(at(m - 1) + kToe + g.edge_margin_m, h.near + 1e-9);
  EXPECT_GE(at(m) - kHeel - g.edge_margin_m, h.far - 1e-9);
  EXPECT_GE(at(m + 1) - kHeel - g.edge_margin_m, h.far - 1e-9);
  for (int i = 0; i < plan.step_count; ++i) {
    EXPECT_GE(plan.steps[static_cast<std::size_t>(i)], g.min_step_ratio * kStep - 1e-9);
    EXPECT_LE(plan.steps[static_cast<std::size_t>(i)], g.max_step_ratio * kStep + 1e-9);
  }
}

TEST(FootstepPlannerTest, HitsTheCrossingFractionsExactly) {
  const GaitConfig g;
  for (double near = 1.5; near <= 2.9; near += 0.05) {
    const std::vector<Hurdle> keep_out{HurdleAt(near, 0.07)};
    const PlannerContext c = Context(keep_out);
    const CrossingPlan plan = PlanBestCrossing(c, keep_out[0], g);
    ExpectCrossesAsPlanned(c, keep_out[0], plan, g);
    EXPECT_DOUBLE_EQ(plan.lead_fraction, g.lead_fraction) << "near " << near;
    EXPECT_DOUBLE_EQ(plan.trail_fraction, g.trail_fraction) << "near " << near;
  }
}

TEST(FootstepPlannerTest, OnlyTheLastTwoStepsBeforeTheCrossingChange) {
  const GaitConfig g;
  const std::vector<Hurdle> keep_out{HurdleAt(2.6, 0.07)};
  const PlannerContext c = Context(keep_out);
  const CrossingPlan plan = PlanCrossing(c, keep_out[0], 4, g);
  ASSERT_TRUE(plan.feasible);
  // Lead lands at footfall 4: steps 2 and 3 may change, step 1 stays normal.
  EXPECT_DOUBLE_EQ(plan.steps[0], kStep);
}

TEST(FootstepPlannerTest, PrefersTheSmallestChange) {
  const GaitConfig g;
  // Met exactly where normal steps nearly fit, the plan hardly departs from normal.
  const std::vector<Hurdle> keep_out{HurdleAt(2.0, 0.05)};
  const PlannerContext c = Context(keep_out);
  const CrossingPlan plan = PlanBestCrossing(c, keep_out[0], g);
  ASSERT_TRUE(plan.feasible);
  for (int i = 0; i < plan.lead_landing - 1; ++i) {
    EXPECT_NEAR(plan.steps[static_cast<std::size_t>(i)] / kStep, 1.0, 0.3);
  }
}

TEST(FootstepPlannerTest, TooDeepAnObstacleCannotBeCrossed) {
  const GaitConfig g;
  const std::vector<Hurdle> keep_out{HurdleAt(2.0, 1.2)};
  const PlannerContext c = Context(keep_out);
  EXPECT_FALSE(PlanBestCrossing(c, keep_out[0], g).feasible);
}

TEST(FootstepPlannerTest, NoFootLandsOnANeighbouringObstacle) {
  const GaitConfig g;
  // Two cans 0.9 m apart.
  const std::vector<Hurdle> keep_out{HurdleAt(2.0, 0.066), HurdleAt(2.9, 0.066)};
  const PlannerContext c = Context(keep_out);
  const CrossingPlan plan = PlanBestCrossing(c, keep_out[0], g);
  ASSERT_TRUE(plan.feasible);
  const std::vector<double> p = Positions(c, plan);
  for (std::size_t i = 3; i < p.size(); ++i) EXPECT_TRUE(FootfallIsClear(c, p[i], g.edge_margin_m));
}

TEST(FootstepPlannerTest, FootfallIsClearKeepsHeelToeAndMargin) {
  const std::vector<Hurdle> keep_out{HurdleAt(1.0, 0.1)};
  const PlannerContext c = Context(keep_out);
  EXPECT_TRUE(FootfallIsClear(c, 1.0 - kToe - 0.02, 0.02));
  EXPECT_FALSE(FootfallIsClear(c, 1.0 - kToe - 0.01, 0.02));
  EXPECT_TRUE(FootfallIsClear(c, 1.1 + kHeel + 0.02, 0.02));
  EXPECT_FALSE(FootfallIsClear(c, 1.05, 0.02));
}

}  // namespace
}  // namespace tauwalk::gait
