// Tunables of footstep timing and placement. Defaults from the paper and human-locomotion-data.md.
#pragma once

namespace tauwalk::gait {

struct GaitConfig {
  // Where each foot passes over an obstacle, as a fraction of its swing by distance (Sparrow et al.
  // 1996 via the paper, section 3).
  double lead_fraction = 0.80;   // (0, 1)
  double trail_fraction = 0.35;  // (0, 1)
  // A plan is accepted when both fractions are within this of their targets.
  double fraction_tolerance = 0.05;  // (0, 0.5)
  // Bounds on any step's length, in normal step lengths.
  double min_step_ratio = 0.6;  // (0, 1]
  double max_step_ratio = 1.4;  // [1, 3)
  // Act when tau(obstacle) - tau(foot) < look_ahead_steps * t_s (the paper: twice the normal step
  // time). tau(foot) is that of the coming footfall, the foot about to be placed.
  double look_ahead_steps = 2.0;  // (0, 10]
  // Minimum toe clearance of a normal swing, over leg length: 1.9 +- 0.5 cm (Moosabhoy & Gard
  // 2006); 2.1 cm for L = 0.93 m.
  double normal_clearance_over_leg = 0.0226;  // (0, 0.2]
  // Toe clearance over an obstacle, over leg length: lead 0.15-0.18 m, trail 0.13-0.15 m for
  // L ~ 0.85-0.93 m (Kuo et al. 2022, Table 1).
  double lead_clearance_over_leg = 0.18;   // (0, 1]
  double trail_clearance_over_leg = 0.15;  // (0, 1]
  // Horizontal margin kept between a planted or lifting foot and an obstacle's edge. [m] [>= 0]
  double edge_margin_m = 0.02;
};

}  // namespace tauwalk::gait
