#include "tauwalk/gait/footstep_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace tauwalk::gait {
namespace {

// Crossing steps differ from normal by nature (the crossing stride is long); departures there cost
// less than departures in the approach, which people keep to the last two steps (Chen et al. 1994).
constexpr double kCrossingStepWeight = 0.25;
// Grid spacings of the search over free step lengths. [m]
constexpr double kCoarseGridM = 0.01;
constexpr double kFineGridM = 0.002;
constexpr double kOneDimensionGridM = 0.002;

struct FractionPair {
  double lead;
  double trail;
};

// The fraction targets to try, nearest the configured ones first: the exact targets, then a grid
// within the tolerance, then a wide grid (a tight cluster of obstacles may allow nothing closer).
std::vector<FractionPair> MakeFractionCandidates(const GaitConfig& config) {
  std::vector<FractionPair> tolerance;
  std::vector<FractionPair> wide;
  const double tol = config.fraction_tolerance;
  for (int i = -2; i <= 2; ++i) {
    for (int j = -2; j <= 2; ++j) {
      if (i == 0 && j == 0) continue;
      tolerance.push_back(
          {config.lead_fraction + 0.5 * tol * i, config.trail_fraction + 0.5 * tol * j});
    }
  }
  for (double lead = 0.50; lead <= 0.951; lead += 0.05) {
    for (double trail = 0.10; trail <= 0.701; trail += 0.05) {
      if (std::abs(lead - config.lead_fraction) <= tol + 1e-9 &&
          std::abs(trail - config.trail_fraction) <= tol + 1e-9) {
        continue;
      }
      wide.push_back({lead, trail});
    }
  }
  const auto by_distance = [&](const FractionPair& a, const FractionPair& b) {
    const auto d = [&](const FractionPair& p) {
      return std::pow(p.lead - config.lead_fraction, 2) +
             std::pow(p.trail - config.trail_fraction, 2);
    };
    const double da = d(a), db = d(b);
    if (da != db) return da < db;
    return a.lead != b.lead ? a.lead < b.lead : a.trail < b.trail;
  };
  std::stable_sort(tolerance.begin(), tolerance.end(), by_distance);
  std::stable_sort(wide.begin(), wide.end(), by_distance);
  std::vector<FractionPair> all{{config.lead_fraction, config.trail_fraction}};
  all.insert(all.end(), tolerance.begin(), tolerance.end());
  all.insert(all.end(), wide.begin(), wide.end());
  return all;
}

// MakeFractionCandidates, which depends on three numbers of the config alone: worked out once per
// thread and kept while they stay the same, so that planning a crossing (every step near an
// obstacle to step over) neither sorts nor allocates.
const std::vector<FractionPair>& FractionCandidates(const GaitConfig& config) {
  struct Kept {
    double lead = std::numeric_limits<double>::quiet_NaN();
    double trail = std::numeric_limits<double>::quiet_NaN();
    double tolerance = std::numeric_limits<double>::quiet_NaN();
    std::vector<FractionPair> candidates;
  };
  thread_local Kept kept;
  if (kept.lead != config.lead_fraction || kept.trail != config.trail_fraction ||
      kept.tolerance != config.fraction_tolerance) {
    kept = {config.lead_fraction, config.trail_fraction, config.fraction_tolerance,
            MakeFractionCandidates(config)};
  }
  return kept.candidates;
}

// One candidate crossing, evaluated: footfall positions from the free step lengths and fractions.
class CrossingEvaluator {
 public:
  CrossingEvaluator(const PlannerContext& context, const Hurdle& hurdle, int lead_landing,
                    const GaitConfig& config)
      : context_(context), hurdle_(hurdle), m_(lead_landing), config_(config) {
    first_free_ = std::max(1, m_ - 2);
    free_count_ = std::max(0, m_ - first_free_);
    step_count_ = m_ + 1;
  }

  int free_count() const { return free_count_; }
  int step_count() const { return step_count_; }

  // Position of footfall n (n may be 0, -1 or -2: the ones already down).
  double Position(int n) const {
    if (n >= 0) return positions_[static_cast<std::size_t>(n)];
    if (n == -1) return -context_.previous_steps[0];
    return -context_.previous_steps[0] - context_.previous_steps[1];
  }

  // Lays out footfalls 1 .. m+1 for the free lengths `free` and the fractions; returns the cost, or
  // infinity when a constraint is broken.
  double Evaluate(const double* free, const FractionPair& fractions) {
    const double nominal = context_.normal_step;
    positions_[0] = 0.0;
    for (int n = 1; n <= step_count_; ++n) {
      double length;
      if (n < first_free_) {
        length = nominal;
      } else if (n < m_) {
        length = free[n - first_free_];
      } else if (n == m_) {
        // Lead swing from footfall m-2 to m passes the middle at the lead fraction.
        const double from = Position(m_ - 2);
        length = from + (Middle(m_) - from) / fractions.lead - Position(n - 1);
      } else {
        // Trail swing from footfall m-1 to m+1 passes the middle at the trail fraction.
        const double from = Position(m_ - 1);
        length = from + (Middle(m_ + 1) - from) / fractions.trail - Position(n - 1);
      }
      positions_[static_cast<std::size_t>(n)] = Position(n - 1) + length;
      lengths_[static_cast<std::size_t>(n - 1)] = length;
    }
    return CostOfLayout();
  }

  const std::array<double, kMaxPlannedSteps>& lengths() const { return lengths_; }

  // The middle of the hurdle along the line of the foot that lands at footfall n.
  double Middle(int n) const { return hurdle_.middle[n & 1]; }

 private:
  double CostOfLayout() const {
    const double nominal = context_.normal_step;
    const double margin = config_.edge_margin_m;
    double cost = 0.0;
    for (int n = 1; n <= step_count_; ++n) {
      const double length = lengths_[static_cast<std::size_t>(n - 1)];
      if (length < config_.min_step_ratio * nominal - 1e-9 ||
          length > config_.max_step_ratio * nominal + 1e-9) {
        return kInfeasible;
      }
      if (!FootfallIsClear(context_, Position(n), margin)) return kInfeasible;
      const double departure = length / nominal - 1.0;
      cost += (n >= m_ ? kCrossingStepWeight : 1.0) * departure * departure;
    }
    // Both feet lift before the hurdle and land beyond it.
    for (const int n : {m_ - 2, m_ - 1}) {
      if (Position(n) + context_.toe + margin > hurdle_.near) return kInfeasible;
    }
    for (const int n : {m_, m_ + 1}) {
      if (Position(n) - context_.heel - margin < hurdle_.far) return kInfeasible;
    }
    return cost;
  }

  static constexpr double kInfeasible = std::numeric_limits<double>::infinity();

  const PlannerContext& context_;
  const Hurdle& hurdle_;
  int m_;
  const GaitConfig& config_;
  int first_free_ = 1;
  int free_count_ = 0;
  int step_count_ = 0;
  std::array<double, kMaxPlannedSteps + 1> positions_{};
  std::array<double, kMaxPlannedSteps> lengths_{};
};

struct Best {
  double cost = std::numeric_limits<double>::infinity();
  std::array<double, 2> free{};
};

// Minimises the cost over the free step lengths (0, 1 or 2 of them) by grid search: convex cost,
// but the keep-outs make the feasible set a union of intervals, which a grid handles plainly.
Best SearchFree(CrossingEvaluator& evaluator, const FractionPair& fractions, double lo, double hi) {
  Best best;
  std::array<double, 2> x{};
  const auto consider = [&](double a, double b) {
    x = {a, b};
    const double cost = evaluator.Evaluate(x.data(), fractions);
    if (cost < best.cost) {
      best.cost = cost;
      best.free = x;
    }
  };
  const int count = evaluator.free_count();
  if (count == 0) {
    consider(0.0, 0.0);
  } else if (count == 1) {
    const int n = static_cast<int>(std::floor((hi - lo) / kOneDimensionGridM));
    for (int i = 0; i <= n; ++i) consider(lo + i * kOneDimensionGridM, 0.0);
  } else {
    const int n = static_cast<int>(std::floor((hi - lo) / kCoarseGridM));
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) consider(lo + i * kCoarseGridM, lo + j * kCoarseGridM);
    }
    if (std::isfinite(best.cost)) {
      const std::array<double, 2> centre = best.free;
      const int k = static_cast<int>(std::round(kCoarseGridM / kFineGridM));
      for (int i = -k; i <= k; ++i) {
        for (int j = -k; j <= k; ++j) {
          const double a = std::clamp(centre[0] + i * kFineGridM, lo, hi);
          const double b = std::clamp(centre[1] + j * kFineGridM, lo, hi);
          consider(a, b);
        }
      }
    }
  }
  return best;
}

}  // namespace

bool FootfallIsClear(const PlannerContext& context, double position, double margin) {
  for (const Hurdle& h : context.keep_out) {
    const bool before = position + context.toe + margin <= h.near;
    const bool beyond = position - context.heel - margin >= h.far;
    if (!before && !beyond) return false;
  }
  return true;
}

CrossingPlan PlanCrossing(const PlannerContext& context, const Hurdle& hurdle, int lead_landing,
                          const GaitConfig& config) {
  CrossingPlan plan;
  plan.lead_landing = lead_landing;
  if (lead_landing < 0 || lead_landing + 1 > kMaxPlannedSteps) return plan;
  CrossingEvaluator evaluator(context, hurdle, lead_landing, config);
  const double lo = config.min_step_ratio * context.normal_step;
  const double hi = config.max_step_ratio * context.normal_step;
  for (const FractionPair& fractions : FractionCandidates(config)) {
    // Once the lead foot is down only the trail fraction is still a choice.
    if (lead_landing == 0 && fractions.lead != config.lead_fraction) continue;
    const Best best = SearchFree(evaluator, fractions, lo, hi);
    if (!std::isfinite(best.cost)) continue;
    evaluator.Evaluate(best.free.data(), fractions);
    plan.feasible = true;
    plan.step_count = evaluator.step_count();
    plan.steps = evaluator.lengths();
    plan.cost = best.cost;
    plan.trail_fraction = fractions.trail;
    if (lead_landing >= 1) {
      plan.lead_fraction = fractions.lead;
    } else {
      const double from = evaluator.Position(-2);
      plan.lead_fraction = (evaluator.Middle(0) - from) / (evaluator.Position(0) - from);
    }
    return plan;
  }
  return plan;
}

CrossingPlan PlanBestCrossing(const PlannerContext& context, const Hurdle& hurdle,
                              const GaitConfig& config) {
  CrossingPlan best;
  double best_deviation = std::numeric_limits<double>::infinity();
  for (int m = 1; m <= 4; ++m) {
    const CrossingPlan plan = PlanCrossing(context, hurdle, m, config);
    if (!plan.feasible) continue;
    const double deviation = std::pow(plan.lead_fraction - config.lead_fraction, 2) +
                             std::pow(plan.trail_fraction - config.trail_fraction, 2);
    // Closest fractions first; then least change; a later crossing wins ties (adjust late).
    if (deviation < best_deviation - 1e-12 ||
        (std::abs(deviation - best_deviation) <= 1e-12 && plan.cost <= best.cost)) {
      best = plan;
      best_deviation = deviation;
    }
  }
  return best;
}

double MaxCrossingDepthInSteps(const body::Body& body, const GaitConfig& config) {
  const double beyond_middle = (1.0 - config.lead_fraction) * 2.0 * config.max_step_ratio;
  const double foot = (body.heel_behind_centre + config.edge_margin_m) / body.step_length;
  return std::max(0.0, 2.0 * (beyond_middle - foot));
}

}  // namespace tauwalk::gait
