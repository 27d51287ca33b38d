// Full-body poses sampled from the locomotion record: the feet follow the footsteps exactly (heel
// strike, foot flat, heel rise and toe-off roll), the legs reach them by analytic two-bone IK, the
// pelvis bobs, sways and turns, the trunk counter-rotates, the arms swing opposite to the legs and
// the head looks ahead, glancing down at an obstacle before crossing it.
#pragma once

#include <memory>

#include "tauwalk/animation/clip.h"
#include "tauwalk/animation/skeleton.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/world/world.h"

namespace tauwalk::animation {

struct PoseConfig {
  double fps = 60.0;  // Frames per second. [1/s] (0, 1000]
  // The stance knee, which sets the pelvis height and so its bob (human-locomotion-data.md
  // section 3, "Knee angle"; the bob comes out at about 4 cm peak to peak, as Inman/Saunders
  // measured): flexion at heel strike, at the end of loading, and from mid stance on. [deg]
  double knee_contact_deg = 4.0;
  double knee_loading_deg = 14.0;
  double knee_mid_stance_deg = 5.0;
  double pelvis_sway_m = 0.02;    // Lateral shift toward the stance foot, each way. [m]
  double pelvis_twist_deg = 4.0;  // Transverse rotation, each way (~4-7 deg, Inman). [deg]
  double arm_swing_deg = 16.0;    // Shoulder flexion/extension each way at 1.35 m/s (30-40 total).
  double elbow_flexion_deg = 15.0;      // Resting elbow flexion. [deg]
  double heel_strike_pitch_deg = 12.0;  // Toe up at heel strike. [deg]
  double toe_off_pitch_deg = 65.0;  // Foot to ground at toe-off, toes bent flat at the ball. [deg]
  double mid_swing_pitch_deg = 10.0;  // Toes down at mid swing, where the toe passes lowest. [deg]
  double early_swing_extra_pitch_deg =
      5.0;                             // Further toes-down rotation just after toe-off. [deg]
  double glance_pitch_max_deg = 25.0;  // Most head pitch when looking down at an obstacle. [deg]
};

// Poses one actor frame by frame, on demand: what a game or crowd engine calls for the actors it
// draws, and what SynthesizeClip runs over every frame (one implementation: frame i of the sampler
// is frame i of the clip, bit for bit).
//
//   animation::PoseSampler sampler(record, skeleton, world, config);  // once per actor
//   animation::Pose pose;                                              // reused every frame
//   sampler.SampleAt(t, &pose);                                        // no allocation
//
// A frame is a function of the record alone, not of the frames before it: the feet, pelvis, trunk,
// arms and head at time t come from the footsteps, root path and crossings. The one exception is
// the pelvis height, smoothed over the frame grid (a moving minimum, then a moving average, each
// over 0.1 s, so the feet stay within reach across the hand-over between stance legs): a frame reads
// the actor's support state at the frames around it, up to 4 * round(0.05 fps) + 1 of them (13 at
// 60 fps). The sampler keeps the latest of these, so that frames sampled in order work out one new
// support state each; a sample far from the last works out all of them, and gives the same pose.
// Between two frames the pose is that at its own time, with the pelvis height interpolated
// linearly between the two frames' (it is defined on the grid).
//
// The record, skeleton and world are referenced, not copied, and must outlive the sampler; the
// config is copied. Sampling changes that cache, so one sampler serves one thread at a time.
// The record is a whole one (SimConfig::history_steps 0): its first steps set off from the stance.
class PoseSampler {
 public:
  // `skeleton` must be MakeSkeleton(actor.body); config.fps must be in (0, 1000].
  PoseSampler(const record::ActorRecord& actor, const Skeleton& skeleton, const world::World& world,
              const PoseConfig& config = {});
  PoseSampler(PoseSampler&&) noexcept;
  PoseSampler& operator=(PoseSampler&&) noexcept;
  ~PoseSampler();

  // The frames of the clip: from t = 0 through the actor's end time and on until the foot that
  // landed last is flat (a fifth of a step). Frame i is at time i / fps. [>= 1]
  int frame_count() const;
  double fps() const;         // config.fps. [1/s]
  double duration_s() const;  // The last frame's time, (frame_count() - 1) / fps. [s]

  // Frame `frame` (in [0, frame_count())), exactly as SynthesizeClip gives it. `out->rotations` is
  // resized to the skeleton's joint count when its size differs (a fresh Pose); a Pose reused
  // from call to call allocates nothing.
  void SampleFrame(int frame, Pose* out);

  // The pose at time `t_s`, which need not fall on a frame (a game's variable frame time): at the
  // frame position t_s * fps, clamped to [0, frame_count() - 1]. At t_s = i / fps this is frame i
  // to within the rounding of t_s * fps (SampleFrame is exact); it moves continuously from one
  // frame to the next. [s] [finite]
  void SampleAt(double t_s, Pose* out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Samples `actor` at config.fps from t = 0 through its end time and on until the foot that landed
// last is flat (a fifth of a step): every frame of a PoseSampler. `skeleton` must be
// MakeSkeleton(actor.body). Frame i is at time i / fps.
Clip SynthesizeClip(const record::ActorRecord& actor, const Skeleton& skeleton,
                    const world::World& world, const PoseConfig& config = {});

}  // namespace tauwalk::animation
