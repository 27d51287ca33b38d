// Figures measured on the full-body animation: from the POSED joints (forward kinematics of every
// frame of the clip), not from the footsteps the clip was made from. They follow the reference
// checker shared/tools/bvhcheck.py where it measures the same thing (contacts, skate, knee
// flexion, crossings, penetrations), so the two agree on the same BVH.
//
// Definitions (frame f is at time f / clip.fps; "foot points" are Foot (ankle), ToeBase (ball) and
// the ToeBase end site (toe tip) of one side):
// - Rest height of a point: its 2nd-percentile height over the clip (sorted[n / 50]), the height it
//   has while planted. A point's sole height is its height minus its rest height.
// - Contact: a run of frames in which the ball (ToeBase) is within kContactHeightM of its rest
//   height.
// - Skate of a contact: the ball's horizontal travel between consecutive frames of the contact that
//   are both within kSkateHeightM of the rest height. [mm]
// - Normal steps: the footsteps (landing order) that are not crossing swings (Footstep::crossing),
//   leaving out the first two and the last two steps (start and stop); all non-crossing steps when
//   the walk has fewer than five. The swing of step i: frames in [lift_s, land_s]; its stance: from
//   land_s to that foot's next lift_s (or the clip's end); its cycle: swing and stance.
// - Knee flexion: 180 deg minus the angle hip-knee-ankle (UpLeg, Leg, Foot): 0 straight, positive
//   bent. The unsigned angle at the knee cannot tell which way it bends, so a hyperextended knee
//   shows as a small positive flexion; knee_min_deg near 0 is the sign to look at.
// - Hip angle: the thigh (UpLeg -> Leg) from the downward vertical, in the vertical plane along the
//   pelvis' heading (Hips' +Z, projected onto the ground); positive forward (flexion), negative
//   backward (extension).
// - Ankle angle: the angle between the shank (Foot -> Leg) and the foot (Foot -> ToeBase) minus
//   its rest-pose value; positive plantarflexed (toes down).
// Medians are upper medians (sorted[n / 2]) as in eval/metrics.h; figures with nothing to measure
// are 0 (and counts 0), never NaN.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tauwalk/animation/clip.h"
#include "tauwalk/animation/skeleton.h"
#include "tauwalk/eval/metrics.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/world/world.h"

namespace tauwalk::eval {

// The ball within this of its rest height is in contact (bvhcheck.py). [m]
inline constexpr double kContactHeightM = 0.02;
// The ball within this of its rest height is on the ground for skate (bvhcheck.py). [m]
inline constexpr double kSkateHeightM = 0.005;
// Loading response: this first part of each stance. [fraction of the stance]
inline constexpr double kLoadingFraction = 0.15;
// Minimum toe clearance is sought over the middle part of each swing, from kMtcBegin to kMtcEnd of
// its duration (the 0.4 of the swing around its middle).
inline constexpr double kMtcBegin = 0.3;
inline constexpr double kMtcEnd = 0.7;

// One obstacle crossing of the record (ActorRecord::crossings) measured on the posed feet: the
// lowest sole height of the foot points that are over the footprint, over the frames of the swing,
// minus the obstacle's height. Empty when that swing is missing or no foot point passed over it.
struct PosedCrossing {
  std::string obstacle;                     // The scene id.
  double obstacle_height_m = 0.0;           // [m]
  std::optional<double> lead_clearance_m;   // [m]
  std::optional<double> trail_clearance_m;  // [m]
};

// A joint or end site inside an obstacle: within its footprint and below its top. Consecutive
// frames of one joint in one obstacle are one episode, reported at its first frame with its
// deepest depth.
struct JointInside {
  std::string obstacle;  // The scene id.
  std::string joint;     // Joint name; an end site is "<joint>_end", as in bvhcheck.py.
  int frame = 0;         // First frame of the episode.
  double t_s = 0.0;      // frame / fps. [s]
  // The shorter way out: min(top - height, horizontal distance to the footprint's edge). [m] [> 0]
  double depth_m = 0.0;
};

struct AnimationMetrics {
  int frames = 0;
  double fps = 0.0;  // [1/s]
  int contacts_left = 0;
  int contacts_right = 0;
  Summary skate_mm;  // Per contact, both feet. [mm]
  int normal_steps = 0;
  // Per normal swing the peak knee flexion of the swinging leg; median over swings. [deg]
  double knee_swing_peak_deg = 0.0;
  // Per normal step the peak knee flexion of the landed leg over the first kLoadingFraction of its
  // stance; median over steps. [deg]
  double knee_loading_peak_deg = 0.0;
  double knee_min_deg = 0.0;  // Lowest knee flexion of either leg over the whole clip. [deg]
  // Largest frame-to-frame change of knee flexion times fps, over the cycles of normal steps.
  double knee_speed_max_deg_per_s = 0.0;  // [deg/s]
  // Per normal cycle the largest and smallest hip angle of that leg; medians over cycles. [deg]
  double hip_flexion_max_deg = 0.0;
  double hip_angle_min_deg = 0.0;  // Negative: extension.
  // Ankle angle at the frame nearest each normal step's lift_s; median over steps. [deg]
  double ankle_toe_off_plantarflexion_deg = 0.0;
  // From the posed contacts: per cycle (one foot's contact start to its next), the contact's share
  // and the share with both feet in contact; medians over cycles.
  double stance_fraction = 0.0;
  double double_support_fraction = 0.0;
  // Per normal swing the lowest sole height of the ball and toe tip over its middle part (kMtcBegin
  // to kMtcEnd); median over swings. [m]
  double min_toe_clearance_m = 0.0;
  std::vector<PosedCrossing> crossings;  // In the record's order.
  Summary lead_clearance_m;              // Over the crossings that have one. [m]
  Summary trail_clearance_m;
  std::vector<JointInside> joints_inside;  // By frame, then obstacle, then joint.
};

// Measures `clip` (of `skeleton`, made from `actor`) in `world`. The skeleton must hold the
// standard leg joints (Left/Right UpLeg, Leg, Foot, ToeBase with an end site); figures that need a
// missing joint stay 0. Same input, same output.
AnimationMetrics MeasureAnimation(const animation::Skeleton& skeleton, const animation::Clip& clip,
                                  const record::ActorRecord& actor, const world::World& world);

}  // namespace tauwalk::eval
