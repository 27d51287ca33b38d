#include "tauwalk/sim/sim_config.h"

#include <cmath>
#include <string>
#include <vector>

#include "tauwalk/core/range_check.h"

namespace tauwalk::sim {

Status ValidateConfig(const SimConfig& c) {
  const RangeCheck checks[] = {
      {"dt_s", c.dt_s, 0.0, 0.1, true},
      {"max_time_s", c.max_time_s, 0.0, 1e6, false},
      {"perception.field_of_view_deg", c.perception.field_of_view_deg, 0.0, 360.0, true},
      {"perception.range_m", c.perception.range_m, 0.0, 1000.0, true},
      {"affordance.max_height_over_leg", c.affordance.max_height_over_leg, 0.0, 0.88, true},
      {"affordance.decision_tau_s", c.affordance.decision_tau_s, 0.0, 20.0, true},
      {"steering.side_clearance_m", c.steering.side_clearance_m, 0.0, 5.0, false},
      {"steering.max_turn_per_step_deg", c.steering.max_turn_per_step_deg, 0.0, 90.0, true},
      {"steering.max_deviation_deg", c.steering.max_deviation_deg, 0.0, 180.0, true},
      {"steering.waypoint_radius_m", c.steering.waypoint_radius_m, 0.0, 10.0, true},
      {"steering.low_obstacle_margin_m", c.steering.low_obstacle_margin_m, 0.0, 1.0, false},
      {"social.tau0_s", c.social.tau0_s, 0.0, 20.0, true},
      {"social.energy_k", c.social.energy_k, 0.0, 1e3, false},
      {"social.max_tau_s", c.social.max_tau_s, 0.0, 60.0, true},
      {"social.neighbour_range_m", c.social.neighbour_range_m, 0.0, 100.0, true},
      {"social.personal_space_m", c.social.personal_space_m, 0.0, 2.0, false},
      {"social.turn_weight", c.social.turn_weight, 0.0, 1e3, false},
      {"social.slow_weight", c.social.slow_weight, 0.0, 1e3, false},
      {"social.min_speed_fraction", c.social.min_speed_fraction, 0.0, 1.0, true},
      {"social.reaction_s", c.social.reaction_s, 0.0, 5.0, false},
      {"social.contact_margin_m", c.social.contact_margin_m, 0.0, 1.0, false},
      {"route_clearance_m", c.route_clearance_m, 0.0, 2.0, false},
      {"gait.lead_fraction", c.gait.lead_fraction, 0.0, 1.0, true},
      {"gait.trail_fraction", c.gait.trail_fraction, 0.0, 1.0, true},
      {"gait.fraction_tolerance", c.gait.fraction_tolerance, 0.0, 0.5, true},
      {"gait.min_step_ratio", c.gait.min_step_ratio, 0.0, 1.0, true},
      {"gait.max_step_ratio", c.gait.max_step_ratio, 1.0, 3.0, false},
      {"gait.look_ahead_steps", c.gait.look_ahead_steps, 0.0, 10.0, true},
      {"gait.normal_clearance_over_leg", c.gait.normal_clearance_over_leg, 0.0, 0.2, true},
      {"gait.lead_clearance_over_leg", c.gait.lead_clearance_over_leg, 0.0, 1.0, true},
      {"gait.trail_clearance_over_leg", c.gait.trail_clearance_over_leg, 0.0, 1.0, true},
      {"gait.edge_margin_m", c.gait.edge_margin_m, 0.0, 0.5, false},
  };
  std::vector<Error> errors;
  if (Status s = navigation::ValidateConfig(c.navigation); !s.ok()) {
    for (Error e : s.errors()) {
      e.path = "navigation." + e.path;
      errors.push_back(std::move(e));
    }
  }
  if (c.threads < 0 || c.threads > 256) {
    errors.push_back(Error{ErrorCode::kInvalidValue, "", "threads",
                           "expected a value in [0, 256], got " + std::to_string(c.threads)});
  }
  if (c.history_steps != 0 &&
      (c.history_steps < kShortestHistorySteps || c.history_steps > 100000)) {
    errors.push_back(Error{ErrorCode::kInvalidValue, "", "history_steps",
                           "expected 0 (the whole walk) or a value in [" +
                               std::to_string(kShortestHistorySteps) + ", 100000], got " +
                               std::to_string(c.history_steps)});
  }
  CheckRanges(checks, RangeText::kFixed, errors);
  return errors;
}

}  // namespace tauwalk::sim
