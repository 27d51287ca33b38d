#include "tauwalk/animation/pose_synthesis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "tauwalk/core/assert.h"
#include "tauwalk/core/easing.h"
#include "tauwalk/gait/swing.h"

namespace tauwalk::animation {
namespace {

using Eigen::AngleAxisd;
using Eigen::Matrix3d;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Legs never straighten past this fraction of their length: no hyperextension, and the knee keeps
// a direction to bend in, so it cannot pop from one side to the other.
constexpr double kMaxReach = 0.9995;
// The pelvis gives way smoothly: its allowed height is min-filtered, then averaged, over this
// window, which keeps it below the allowed height everywhere. [s]
constexpr double kGiveWayWindowS = 0.10;
// The pelvis height set by the stance knee is smoothed over this window, so that the hand-over
// from one stance leg to the other at heel strike is seamless. [s]
constexpr double kStanceHeightWindowS = 0.08;
// Where the stance knee is most flexed (end of loading) and straight again, in fractions of the
// stance.
constexpr double kLoadingPeakPhase = 0.22;
constexpr double kMidStancePhase = 0.6;
// The swinging foot's forward speed at toe-off, over the body's.
constexpr double kToeOffSpeedOfBody = 2.0;
// Fraction of the swing time by which the toes, bent at toe-off, are straight again.
constexpr double kToeStraightenBy = 0.12;
// The ball of the foot leaves the ground before the toes do: over the last part of the heel rise
// (this fraction of it on) the foot rolls about the toe tip, and the ball is this high at toe-off,
// so the swing can set off at speed without the ball sliding on the ground. [m]
constexpr double kToePivotFrom = 0.7;
constexpr double kBallLiftAtToeOffM = 0.015;
// Reference height for the amplitudes in PoseConfig. [m]
constexpr double kReferenceHeightM = 1.75;
// Timing of the foot roll, in normal step times: foot flat after heel strike (~8-10 % of the
// cycle), heel rise before toe-off (heel-off at ~35-40 % of the cycle, toe-off at ~60 %).
constexpr double kFootFlatSteps = 0.18;
constexpr double kHeelRiseSteps = 0.44;
// The glance at an obstacle: people fixate it about two steps before crossing.
constexpr double kGlanceLeadSteps = 2.0;
constexpr double kGlanceRampS = 0.3;
// Of a downward gaze shift, the part the head makes (the eyes make the rest): about half for
// looking down at the ground ahead in walking.
constexpr double kHeadShareOfGaze = 0.5;

double Clamp01(double x) { return std::clamp(x, 0.0, 1.0); }
// Progress of a swinging foot along its swing, by time fraction: the cubic that leaves toe-off with
// the velocity `start` (in swing lengths per swing time, [0, 1]) the rolling foot already has and
// arrives at heel strike at rest. Its speed peaks a little before mid swing at about 1.4 times the
// mean and falls off steeply at the end, as the swinging foot of people does (it reaches forward,
// then comes down onto the ground), so the foot does not drift back before it lands.
double SwingProgress(double x, double start) {
  x = Clamp01(x);
  return x * (start + x * ((3.0 - 2.0 * start) + x * (start - 2.0)));
}
// The time fraction at which SwingProgress reaches `s`.
double InverseSwingProgress(double s, double start) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (SwingProgress(mid, start) < s ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Vec3 Ground(const Vec2& p, double y = 0.0) { return {p.x(), y, p.y()}; }
Vec2 Horizontal(const Vec3& p) { return {p.x(), p.z()}; }

// The world rotation that turns the rest pose (facing +Z) to face ground heading `yaw` (yaw 0 =
// +X).
Quat FacingYaw(double yaw) { return Quat(AngleAxisd(yaw + 0.5 * kPi, Vec3::UnitY())); }
// Rotation about the joint's own left-right axis: positive points the toes (or the face) down.
Quat PitchDown(double angle) { return Quat(AngleAxisd(angle, Vec3::UnitX())); }

// An orthonormal frame with its second axis along `bone` and its first as close to `hinge` as
// possible: the legs bend about the hinge.
Matrix3d Frame(const Vec3& hinge, const Vec3& bone) {
  const Vec3 b = bone.normalized();
  Vec3 h = hinge - hinge.dot(b) * b;
  if (h.norm() < 1e-9) h = b.unitOrthogonal();
  h.normalize();
  Matrix3d m;
  m.col(0) = h;
  m.col(1) = b;
  m.col(2) = h.cross(b);
  return m;
}

// The foot in its rest frame, relative to the ankle joint (LeftFoot): the ball joint (ToeBase) and
// the points of the sole that can touch the ground.
struct FootModel {
  Vec3 ball;       // ToeBase offset.
  Vec3 heel_sole;  // Under the heel.
  Vec3 ball_sole;  // Under the ball.
  Vec3 toe_sole;   // Under the toe tip, relative to the ball joint (bends with the toes).
};

FootModel MakeFootModel(const Skeleton& skeleton, const body::Body& body, int ball) {
  FootModel f;
  const double ankle_height = body.ankle_height;
  f.ball = skeleton.joints[ball].offset;
  f.heel_sole = {0.0, -ankle_height, -body::kAnkleFromHeelRatio * body.foot_length};
  f.ball_sole = {0.0, -ankle_height, f.ball.z()};
  const double ball_height = ankle_height + f.ball.y();
  f.toe_sole = {0.0, -ball_height, skeleton.joints[ball].end_site.z()};
  return f;
}

struct FootPose {
  Vec3 ankle = Vec3::Zero();
  Quat rotation = Quat::Identity();  // World rotation of the foot.
  double toe_bend = 0.0;             // ToeBase rotation about its left-right axis. [rad]
  double yaw = 0.0;                  // Ground heading of the foot. [rad]
};

double LowestSole(const FootModel& f, const Quat& r, double toe_bend) {
  const Vec3 toe = f.ball + PitchDown(toe_bend) * f.toe_sole;
  return std::min({(r * f.heel_sole).y(), (r * f.ball_sole).y(), (r * toe).y()});
}

// The foot centre (midpoint of ankle and ball, on the ground) of a pose.
Vec2 CentreOf(const FootModel& f, const FootPose& p) {
  return Horizontal(p.ankle + 0.5 * (p.rotation * f.ball));
}

// A foot whose centre is at `centre` and whose lowest sole point is `sole_height` above the ground.
FootPose PlaceFoot(const FootModel& f, const Vec2& centre, double yaw, double pitch,
                   double toe_bend, double sole_height) {
  FootPose p;
  p.yaw = yaw;
  p.rotation = FacingYaw(yaw) * PitchDown(pitch);
  p.toe_bend = toe_bend;
  const Vec3 half_ball = 0.5 * (p.rotation * f.ball);
  p.ankle =
      Ground(centre - Horizontal(half_ball), sole_height - LowestSole(f, p.rotation, toe_bend));
  return p;
}

// A foot pitched about a point of its sole that stays where it touches the ground.
FootPose RollAbout(const FootPose& flat, const Vec3& sole_point, double pitch, double toe_bend) {
  FootPose p = flat;
  const Vec3 contact = flat.ankle + flat.rotation * sole_point;
  p.rotation = FacingYaw(flat.yaw) * PitchDown(pitch);
  p.toe_bend = toe_bend;
  p.ankle = contact - p.rotation * sole_point;
  return p;
}

// One foot's timeline: stances (planted) and swings (footsteps), alternating.
struct Stance {
  double from_s = -kInfinity;  // Heel strike (or -inf: standing from the start).
  double to_s = kInfinity;     // Toe-off (or +inf: standing at the end).
  Vec2 centre = Vec2::Zero();
  double yaw = 0.0;
};

class FootTrack {
 public:
  FootTrack(const record::ActorRecord& actor, record::Foot foot, const FootModel& model,
            const PoseConfig& config)
      : actor_(actor), model_(model), config_(config) {
    Stance first;
    first.centre = foot == record::Foot::kLeft ? actor.stance_left : actor.stance_right;
    first.yaw = actor.stance_yaw;
    stances_.push_back(first);
    for (std::size_t i = 0; i < actor.footsteps.size(); ++i) {
      const record::Footstep& s = actor.footsteps[i];
      if (s.foot != foot) continue;
      stances_.back().to_s = s.lift_s;
      swings_.push_back(i);
      Stance next;
      next.from_s = s.land_s;
      next.centre = s.to;
      next.yaw = s.to_yaw;
      stances_.push_back(next);
    }
    sorted_ = std::is_sorted(stances_.begin(), stances_.end(),
                             [](const Stance& a, const Stance& b) { return a.to_s < b.to_s; });
  }

  // The stance under way at t (heel strike to toe-off), or null while the foot swings.
  const Stance* CurrentStance(double t) const {
    const std::size_t k = FirstEndingAtOrAfter(t);
    if (k == stances_.size()) return &stances_.back();
    return t >= stances_[k].from_s || k == 0 ? &stances_[k] : nullptr;
  }

  FootPose At(double t) const {
    // Stance k spans [stances_[k].from_s, stances_[k].to_s]; swing k lies between stance k and k+1.
    const std::size_t k = FirstEndingAtOrAfter(t);
    if (k == stances_.size()) return StanceAt(stances_.back(), t);
    if (t >= stances_[k].from_s || k == 0) return StanceAt(stances_[k], t);
    return SwingAt(k - 1, t);
  }

 private:
  // The first stance k with t <= stances_[k].to_s (stances_.size() when none): a binary search
  // when the toe-offs are in order, as a foot's swings are, else a scan that finds the same.
  std::size_t FirstEndingAtOrAfter(double t) const {
    if (sorted_) {
      const auto it = std::lower_bound(stances_.begin(), stances_.end(), t,
                                       [](const Stance& s, double time) { return s.to_s < time; });
      return static_cast<std::size_t>(it - stances_.begin());
    }
    for (std::size_t k = 0; k < stances_.size(); ++k) {
      if (t <= stances_[k].to_s) return k;
    }
    return stances_.size();
  }

  double StepTime() const { return actor_.body.step_time; }

  FootPose StanceAt(const Stance& s, double t) const {
    const FootPose flat = PlaceFoot(model_, s.centre, s.yaw, 0.0, 0.0, 0.0);
    const double duration = s.to_s - s.from_s;
    const double foot_flat = std::min(kFootFlatSteps * StepTime(), 0.3 * duration);
    const double heel_rise = std::min(kHeelRiseSteps * StepTime(), 0.5 * duration);
    const double strike = DegToRad(config_.heel_strike_pitch_deg);
    const double toe_off = DegToRad(config_.toe_off_pitch_deg);
    if (std::isfinite(s.from_s) && t < s.from_s + foot_flat) {
      // Heel rocker: toe up at heel strike, lowering about the heel to foot flat.
      const double pitch = -strike * (1.0 - SmoothStep((t - s.from_s) / foot_flat));
      return RollAbout(flat, model_.heel_sole, pitch, 0.0);
    }
    if (std::isfinite(s.to_s) && t > s.to_s - heel_rise) {
      // Heel rise to toe-off about the ball joint, which stays put (no skate), the toes bending
      // there and staying flat on the ground; at the end the foot rolls on over the toe tip, which
      // stays put in turn, and the ball lifts.
      const double x = (t - (s.to_s - heel_rise)) / heel_rise;
      const double pitch = toe_off * 0.5 * (x + x * x);
      const double lift =
          ToeLiftAtToeOff() * SmoothStep((x - kToePivotFrom) / (1.0 - kToePivotFrom));
      return RollAboutToeTip(flat, pitch, lift);
    }
    return flat;
  }

  // The angle of the toes to the ground at toe-off that lifts the ball kBallLiftAtToeOffM. [rad]
  double ToeLiftAtToeOff() const {
    const double toe_length = std::max(model_.toe_sole.z(), 1e-6);
    return std::asin(std::min(1.0, kBallLiftAtToeOffM / toe_length));
  }

  // The foot pitched by `pitch`, its toes at `lift` to the ground, pivoting about the tip of the
  // toes. The pivot is the tip at the height of the ball joint (the toes' End Site), so that the
  // ball rises straight up off the ground rather than rolling back over it.
  FootPose RollAboutToeTip(const FootPose& flat, double pitch, double lift) const {
    FootPose p = flat;
    const Vec3 toe{0.0, 0.0, model_.toe_sole.z()};
    const Vec3 tip = flat.ankle + flat.rotation * (model_.ball + toe);
    p.rotation = FacingYaw(flat.yaw) * PitchDown(pitch);
    p.toe_bend = lift - pitch;
    p.ankle = tip - p.rotation * (model_.ball + PitchDown(p.toe_bend) * toe);
    return p;
  }

  FootPose SwingAt(std::size_t swing, double t) const {
    const record::Footstep& step = actor_.footsteps[swings_[swing]];
    const Stance& before = stances_[swing];
    const Stance& after = stances_[swing + 1];
    const double duration = std::max(step.land_s - step.lift_s, 1e-6);
    const double u = Clamp01((t - step.lift_s) / duration);  // time fraction
    // At toe-off the foot already moves forward at about walking speed: it leaves the ground
    // rolling, and a foot that lingered behind would leave the leg too short to reach it.
    const double length = std::max((step.to - step.from).norm(), 1e-6);
    const double start =
        std::clamp(kToeOffSpeedOfBody * actor_.body.speed * duration / length, 0.0, 1.0);
    const double s = SwingProgress(u, start);
    const double strike = DegToRad(config_.heel_strike_pitch_deg);
    const double toe_off = DegToRad(config_.toe_off_pitch_deg);
    // The foot's pitch through the swing, by time: it keeps rotating toes-down just after toe-off
    // (the heel rises as the knee flexes), levels out by mid swing with the toes a little down
    // where the toe passes closest to the ground, and turns its toes up in time for the heel
    // strike. Over an obstacle it is carried level while over it.
    double level_by = 0.45;
    double toes_up_from = 0.45;
    double mid = DegToRad(config_.mid_swing_pitch_deg);
    if (step.crossing) {
      mid = 0.0;
      level_by = std::min(level_by, InverseSwingProgress(step.hold_begin, start));
      toes_up_from = std::max(toes_up_from, InverseSwingProgress(step.hold_end, start));
    }
    const double toes_up_by = toes_up_from + 0.6 * (1.0 - toes_up_from);
    const double peak_at = 0.35 * level_by;
    const double peak = toe_off + DegToRad(config_.early_swing_extra_pitch_deg);
    double pitch = -strike;
    if (u < peak_at) {
      pitch = toe_off + (peak - toe_off) * SmoothStep(u / peak_at);
    } else if (u < level_by) {
      pitch = peak + (mid - peak) * SmoothStep((u - peak_at) / (level_by - peak_at));
    } else if (u < toes_up_from) {
      pitch = mid;
    } else if (u < toes_up_by) {
      pitch = mid + (-strike - mid) * SmoothStep((u - toes_up_from) / (toes_up_by - toes_up_from));
    }
    // The toes leave the ground straightening at once, so the ball is lifted clear before the foot
    // travels: nothing drags.
    const double toe_bend =
        (ToeLiftAtToeOff() - toe_off) * (1.0 - SmoothStep(u / kToeStraightenBy));
    // Where the foot centre is at toe-off and at heel strike, given the roll: blended in so that
    // the swing starts and ends exactly on the stance poses.
    const FootPose lift_pose = StanceAt(before, step.lift_s);
    const FootPose land_pose = StanceAt(after, step.land_s);
    const Vec2 lift_offset = CentreOf(model_, lift_pose) - step.from;
    const Vec2 land_offset = CentreOf(model_, land_pose) - step.to;
    const Vec2 centre = step.from + s * (step.to - step.from) +
                        (1.0 - SmoothStep(u / 0.35)) * lift_offset +
                        SmoothStep((u - 0.65) / 0.35) * land_offset;
    const double yaw = step.from_yaw + s * WrapAngle(step.to_yaw - step.from_yaw);
    return PlaceFoot(model_, centre, yaw, pitch, toe_bend, gait::SoleHeightAt(step, s));
  }

  const record::ActorRecord& actor_;
  const FootModel& model_;
  const PoseConfig& config_;
  std::vector<Stance> stances_;
  std::vector<std::size_t> swings_;
  bool sorted_ = true;
};

// The support pattern: between consecutive landings the pelvis bobs once (lowest at each heel
// strike, in double support), sways toward the foot in stance and turns.
struct SupportPhase {
  double u = 0.0;       // Fraction of the step since the last landing. [0, 1]
  double side = 0.0;    // +1 left foot in stance, -1 right.
  double envelope = 0;  // 0 standing, 1 walking: ramps in over the first step, out over the last.
  double left_forward = 0.0;  // +1 when the left leg is at its most forward, -1 most back.
};

class SupportTrack {
 public:
  explicit SupportTrack(const record::ActorRecord& actor) {
    if (actor.footsteps.empty()) return;
    // The stance foot before the first landing is the one that did not step first.
    landings_.push_back({actor.footsteps.front().lift_s, record::Other(actor.footsteps.front().foot)});
    for (const record::Footstep& s : actor.footsteps) landings_.push_back({s.land_s, s.foot});
    first_land_ = actor.footsteps.front().land_s;
    last_land_ = actor.footsteps.back().land_s;
    second_last_land_ = actor.footsteps.size() >= 2
                            ? actor.footsteps[actor.footsteps.size() - 2].land_s
                            : first_land_;
  }

  SupportPhase At(double t) const {
    SupportPhase p;
    if (landings_.size() < 2) return p;
    if (t <= landings_.front().t || t >= last_land_) {
      const bool start = t <= landings_.front().t;
      const Landing& l = start ? landings_.front() : landings_.back();
      p.side = record::SideSign(l.foot);
      return p;
    }
    const auto next = std::upper_bound(landings_.begin(), landings_.end(), t,
                                       [](double time, const Landing& l) { return time < l.t; });
    const Landing& a = *(next - 1);
    const Landing& b = *next;
    p.u = Clamp01((t - a.t) / std::max(b.t - a.t, 1e-6));
    p.side = record::SideSign(a.foot);
    p.envelope = SmoothStep((t - landings_.front().t) / (first_land_ - landings_.front().t)) *
                 (1.0 - SmoothStep((t - second_last_land_) / (last_land_ - second_last_land_)));
    // The leg that has just landed is forward; by the next landing it is back.
    p.left_forward = p.side * std::cos(kPi * p.u);
    return p;
  }

 private:
  struct Landing {
    double t;
    record::Foot foot;
  };
  std::vector<Landing> landings_;
  double first_land_ = 0.0;
  double last_land_ = 0.0;
  double second_last_land_ = 0.0;
};

struct Chain {
  int up_leg, leg, foot, toe;
  int shoulder, arm, fore_arm, hand;
};

Chain ChainOf(const Skeleton& s, const char* side) {
  const std::string p = side;
  return {s.Find(p + "UpLeg"),    s.Find(p + "Leg"), s.Find(p + "Foot"),    s.Find(p + "ToeBase"),
          s.Find(p + "Shoulder"), s.Find(p + "Arm"), s.Find(p + "ForeArm"), s.Find(p + "Hand")};
}

// Head pitch (down) for looking at obstacles about to be crossed: from two steps before the lead
// swing until it lifts. [rad]
double GlancePitch(const record::ActorRecord& actor, const world::World& world, double t,
                   const Vec2& eye, double max_pitch) {
  double pitch = 0.0;
  for (const record::Crossing& c : actor.crossings) {
    // Crossings number their swings in the whole walk (a bounded history keeps the last only).
    const int lead = c.lead_step - actor.first_footstep;
    if (lead < 0 || lead >= static_cast<int>(actor.footsteps.size())) continue;
    const double lift = actor.footsteps[static_cast<std::size_t>(lead)].lift_s;
    const double begin = lift - kGlanceLeadSteps * actor.body.step_time;
    const double weight = SmoothStep((t - (begin - kGlanceRampS)) / kGlanceRampS) *
                          (1.0 - SmoothStep((t - lift) / kGlanceRampS));
    if (weight <= 0.0) continue;
    const world::Obstacle& o = world.obstacle(c.obstacle);
    const double distance = std::max(world::DistanceTo(o, eye), 0.3);
    // The eyes take part of the gaze shift; the head turns down by about half of it.
    const double look = kHeadShareOfGaze * std::atan2(actor.body.eye_height - o.height, distance);
    pitch = std::max(pitch, weight * std::min(look, max_pitch));
  }
  return pitch;
}

// The stance knee's flexion through the stance, by fraction of it: nearly straight at heel strike,
// flexing in loading (the first ~20 % of stance, 10-12 % of the cycle) and back to nearly straight
// by mid stance (human-locomotion-data.md section 3, "Knee angle"). The pelvis height follows from
// it; late in the stance the other foot has landed and sets the height instead. [rad]
double StanceKneeFlexion(double phase, const PoseConfig& config) {
  const double contact = DegToRad(config.knee_contact_deg);
  const double loading = DegToRad(config.knee_loading_deg);
  const double mid = DegToRad(config.knee_mid_stance_deg);
  if (phase < kLoadingPeakPhase) {
    return contact + (loading - contact) * SmoothStep(phase / kLoadingPeakPhase);
  }
  return loading + (mid - loading) * SmoothStep((phase - kLoadingPeakPhase) /
                                                (kMidStancePhase - kLoadingPeakPhase));
}

// The distance from hip to ankle of a leg whose knee is flexed by `knee`. [m]
double HipToAnkle(double thigh, double shank, double knee) {
  return std::sqrt(thigh * thigh + shank * shank + 2.0 * thigh * shank * std::cos(knee));
}

// The joints a pose sets, found once. The skeleton is MakeSkeleton's: all of them are there.
struct Joints {
  int hips = -1;
  int spine[3] = {-1, -1, -1};
  int neck = -1;
  int head = -1;
  Chain left{};
  Chain right{};
};

Joints FindJoints(const Skeleton& skeleton) {
  Joints j;
  j.hips = skeleton.Find("Hips");
  j.spine[0] = skeleton.Find("Spine");
  j.spine[1] = skeleton.Find("Spine1");
  j.spine[2] = skeleton.Find("Spine2");
  j.neck = skeleton.Find("Neck");
  j.head = skeleton.Find("Head");
  j.left = ChainOf(skeleton, "Left");
  j.right = ChainOf(skeleton, "Right");
  TAUWALK_ASSERT(j.hips == 0 && j.neck >= 0 && j.head >= 0 && j.left.toe >= 0 && j.right.toe >= 0);
  return j;
}

// Half a smoothing window in frames, at least one. [frames]
int HalfWindowFrames(double window_s, double fps) {
  return std::max(1, static_cast<int>(std::round(0.5 * window_s * fps)));
}

}  // namespace

// What a frame needs of the support at one grid time: the feet, the pelvis in the ground plane
// and the heights the stance leg gives and both legs allow. The pose of a frame reads it at its
// own time and, for the pelvis height, at the grid times around it.
struct PoseSampler::Impl {
  static constexpr std::int64_t kNoFrame = std::numeric_limits<std::int64_t>::min();
  struct FrameState {
    // The frame it is of, in the cache; kNoFrame: none (empty, or between frames).
    std::int64_t frame = kNoFrame;
    FootPose feet[2];
    Vec2 pelvis = Vec2::Zero();
    double heading = 0.0;
    double twist = 0.0;
    double stance_y = 0.0;
    double allowed_y = 0.0;
    SupportPhase phase;
  };

  Impl(const record::ActorRecord& actor_in, const Skeleton& skeleton_in, const world::World& world_in,
       const PoseConfig& config_in)
      : actor(actor_in),
        skeleton(skeleton_in),
        world(world_in),
        config(config_in),
        joints(FindJoints(skeleton_in)),
        left_model(MakeFootModel(skeleton_in, actor_in.body, joints.left.toe)),
        right_model(MakeFootModel(skeleton_in, actor_in.body, joints.right.toe)),
        left_track(actor_in, record::Foot::kLeft, left_model, config),
        right_track(actor_in, record::Foot::kRight, right_model, config),
        support(actor_in) {
    TAUWALK_ASSERT(std::isfinite(config.fps) && config.fps > 0.0 && config.fps <= 1000.0);
    const body::Body& body = actor.body;
    scale = body.height / kReferenceHeightM;
    thigh = skeleton.joints[static_cast<std::size_t>(joints.left.leg)].offset.norm();
    shank = skeleton.joints[static_cast<std::size_t>(joints.left.foot)].offset.norm();
    reach = kMaxReach * (thigh + shank);
    nominal_stance_s = body.step_time * (1.0 + body.double_support);
    arm_swing = DegToRad(config.arm_swing_deg) * body.speed / body::kReferenceSpeed;
    elbow = DegToRad(config.elbow_flexion_deg);
    // On past the end time until the last foot to land is flat on the ground.
    const double end_s =
        actor.time_s + (actor.footsteps.empty() ? 0.0 : kFootFlatSteps * body.step_time);
    frames = static_cast<int>(std::ceil(end_s * config.fps - 1e-9)) + 1;
    give_way_half = HalfWindowFrames(kGiveWayWindowS, config.fps);
    stance_half = HalfWindowFrames(kStanceHeightWindowS, config.fps);
    // A frame's pelvis height reads the frames within two give-way half windows (a minimum, then
    // an average of minima) and one stance half window, which is the shorter; a sample between
    // two frames reads those of both.
    reach_frames = std::max(2 * give_way_half, stance_half);
    cache.resize(static_cast<std::size_t>(2 * reach_frames + 2));
  }

  // The support state at frame position `position`, i.e. time position / fps.
  void ComputeState(double position, FrameState& f) const {
    const double t = position / config.fps;
    f.feet[0] = left_track.At(t);
    f.feet[1] = right_track.At(t);
    const record::RootKey root = record::RootAt(actor, t);
    f.phase = support.At(t);
    f.heading = root.yaw;
    const Vec2 left_of = LeftOf(YawToDirection(root.yaw));
    const double sway =
        config.pelvis_sway_m * scale * f.phase.envelope * f.phase.side * std::sin(kPi * f.phase.u);
    f.pelvis = root.position + sway * left_of;
    // The leg that has just landed is forward: its side of the pelvis turns forward with it.
    f.twist = -DegToRad(config.pelvis_twist_deg) * f.phase.envelope * f.phase.side *
              std::cos(kPi * f.phase.u);
    const Quat pelvis_rotation = Quat(AngleAxisd(f.heading + 0.5 * kPi + f.twist, Vec3::UnitY()));
    // The highest the pelvis may be for both feet to stay within reach.
    f.allowed_y = kInfinity;
    // The pelvis height is the one the leg that landed last gives with its knee flexed as people
    // flex it in stance: lowest just after heel strike (loading), highest at mid stance.
    double latest_landing = -kInfinity;
    f.stance_y = kInfinity;
    for (int side = 0; side < 2; ++side) {
      const int up_leg = side == 0 ? joints.left.up_leg : joints.right.up_leg;
      const Vec3 hip_offset =
          pelvis_rotation * skeleton.joints[static_cast<std::size_t>(up_leg)].offset;
      const Vec2 hip = f.pelvis + Horizontal(hip_offset);
      const Vec3& ankle = f.feet[side].ankle;
      const double horizontal = (hip - Horizontal(ankle)).norm();
      const auto height_with_leg = [&](double leg) {
        return ankle.y() + std::sqrt(std::max(0.0, leg * leg - horizontal * horizontal)) -
               hip_offset.y();
      };
      f.allowed_y = std::min(f.allowed_y, height_with_leg(reach));
      const Stance* stance = (side == 0 ? left_track : right_track).CurrentStance(t);
      if (stance == nullptr || stance->from_s < latest_landing) continue;
      latest_landing = stance->from_s;
      const double duration =
          std::isfinite(stance->to_s) ? stance->to_s - stance->from_s : nominal_stance_s;
      const double phase =
          std::isfinite(stance->from_s) ? Clamp01((t - stance->from_s) / duration) : 1.0;
      f.stance_y = height_with_leg(
          std::min(reach, HipToAnkle(thigh, shank, StanceKneeFlexion(phase, config))));
    }
  }

  // The support state of frame `frame`, from the cache when it holds it. The ring has a slot for
  // each frame a sample reads (within reach_frames of the two frames around it), so one sample's
  // reads never evict each other, and a sample a frame after the last reuses all but one.
  const FrameState& StateAt(std::int64_t frame) {
    const std::int64_t size = static_cast<std::int64_t>(cache.size());
    FrameState& f = cache[static_cast<std::size_t>((frame % size + size) % size)];
    if (f.frame != frame) {
      ComputeState(static_cast<double>(frame), f);
      f.frame = frame;
    }
    return f;
  }

  bool OnGrid(std::int64_t frame) const { return frame >= 0 && frame < frames; }

  // The pelvis height at frame `frame`: the height the stance knee gives, averaged so that the
  // hand-over from one stance leg to the other at heel strike is seamless, or lower where a foot
  // would be out of reach (the pelvis gives way: a moving minimum then a moving average of the
  // allowed height, which never exceeds it, so the feet stay on their footsteps). The windows are
  // cut short at the ends of the clip.
  double PelvisHeightAt(std::int64_t frame) {
    double allowed_sum = 0.0;
    int allowed_count = 0;
    for (std::int64_t a = frame - give_way_half; a <= frame + give_way_half; ++a) {
      if (!OnGrid(a)) continue;
      double minimum = kInfinity;
      for (std::int64_t b = a - give_way_half; b <= a + give_way_half; ++b) {
        if (OnGrid(b)) minimum = std::min(minimum, StateAt(b).allowed_y);
      }
      allowed_sum += minimum;
      ++allowed_count;
    }
    double stance_sum = 0.0;
    int stance_count = 0;
    for (std::int64_t k = frame - stance_half; k <= frame + stance_half; ++k) {
      if (!OnGrid(k)) continue;
      stance_sum += StateAt(k).stance_y;
      ++stance_count;
    }
    return std::min(stance_sum / stance_count, allowed_sum / allowed_count);
  }

  // The pose at frame position x (in [0, frames - 1]). On a frame, everything is that frame's;
  // between two, the support state is worked out at x itself and the pelvis height, which is
  // filtered on the frame grid, is interpolated linearly between theirs.
  void Sample(double x, Pose* out) {
    const std::int64_t frame = static_cast<std::int64_t>(std::floor(x));
    const double fraction = x - static_cast<double>(frame);
    double pelvis_y = PelvisHeightAt(frame);
    const FrameState* state = nullptr;
    if (fraction > 0.0) {
      const double next_y = PelvisHeightAt(frame + 1);
      pelvis_y += fraction * (next_y - pelvis_y);
      ComputeState(x, between);
      state = &between;
    } else {
      state = &StateAt(frame);
    }
    const FrameState& f = *state;
    const double t = x / config.fps;

    Pose& pose = *out;
    const std::size_t joint_count = skeleton.joints.size();
    if (pose.rotations.size() != joint_count) {
      pose.rotations.assign(joint_count, Quat::Identity());
    } else {
      std::fill(pose.rotations.begin(), pose.rotations.end(), Quat::Identity());
    }
    const auto rotation = [&pose](int joint) -> Quat& {
      return pose.rotations[static_cast<std::size_t>(joint)];
    };
    const auto offset = [this](int joint) -> const Vec3& {
      return skeleton.joints[static_cast<std::size_t>(joint)].offset;
    };
    pose.root_position = Ground(f.pelvis, pelvis_y);
    const Quat pelvis_world = Quat(AngleAxisd(f.heading + 0.5 * kPi + f.twist, Vec3::UnitY()));
    rotation(joints.hips) = pelvis_world;

    // Legs: two-bone IK, the knee bending toward where the foot points.
    for (int side = 0; side < 2; ++side) {
      const Chain& c = side == 0 ? joints.left : joints.right;
      const FootPose& foot = f.feet[side];
      const Vec3 hip = pose.root_position + pelvis_world * offset(c.up_leg);
      const Vec3 to_ankle = foot.ankle - hip;
      const double distance = to_ankle.norm();
      const Vec3 down = to_ankle / distance;
      const Vec2 foot_forward = YawToDirection(foot.yaw);
      Vec3 forward = Ground(foot_forward);
      forward -= forward.dot(down) * down;
      if (forward.norm() < 1e-6) forward = pelvis_world * Vec3::UnitZ();
      forward.normalize();
      const double d = std::clamp(distance, std::abs(thigh - shank) + 1e-6, reach);
      const double cos_hip =
          std::clamp((thigh * thigh + d * d - shank * shank) / (2.0 * thigh * d), -1.0, 1.0);
      const double hip_angle = std::acos(cos_hip);
      const Vec3 knee = hip + thigh * (std::cos(hip_angle) * down + std::sin(hip_angle) * forward);
      const Vec3 hinge = forward.cross(down);
      const Matrix3d thigh_world =
          Frame(hinge, knee - hip) * Frame(Vec3::UnitX(), offset(c.leg)).transpose();
      const Matrix3d shank_world =
          Frame(hinge, foot.ankle - knee) * Frame(Vec3::UnitX(), offset(c.foot)).transpose();
      const Quat thigh_q = Quat(thigh_world).normalized();
      const Quat shank_q = Quat(shank_world).normalized();
      rotation(c.up_leg) = (pelvis_world.conjugate() * thigh_q).normalized();
      rotation(c.leg) = (thigh_q.conjugate() * shank_q).normalized();
      rotation(c.foot) = (shank_q.conjugate() * foot.rotation).normalized();
      rotation(c.toe) = PitchDown(foot.toe_bend);
    }

    // Trunk counter-rotation: the thorax turns against the pelvis; the neck undoes it so the head
    // stays facing the way the walker goes.
    Quat thorax = pelvis_world;
    const Quat turn(AngleAxisd(-2.0 * f.twist / 3.0, Vec3::UnitY()));  // the same at all three
    for (const int joint : joints.spine) {
      rotation(joint) = turn;
      thorax = thorax * turn;
    }
    rotation(joints.neck) = Quat(AngleAxisd(f.twist, Vec3::UnitY()));
    const double glance =
        GlancePitch(actor, world, t, f.pelvis, DegToRad(config.glance_pitch_max_deg));
    rotation(joints.head) = PitchDown(glance);

    // Arms swing opposite to the legs, the elbows slightly bent, more so in the forward swing.
    for (int side = 0; side < 2; ++side) {
      const Chain& c = side == 0 ? joints.left : joints.right;
      const double outward = side == 0 ? 1.0 : -1.0;
      const double leg_forward = side == 0 ? f.phase.left_forward : -f.phase.left_forward;
      const double swing = -arm_swing * f.phase.envelope * leg_forward;
      const Quat shoulder_world = thorax;  // the clavicle stays at rest
      const Vec3 arm_direction =
          (thorax * Vec3(0.12 * outward, -std::cos(swing), std::sin(swing))).normalized();
      const Vec3 arm_rest = shoulder_world * offset(c.fore_arm).normalized();
      const Quat arm_world =
          (Quat::FromTwoVectors(arm_rest, arm_direction) * shoulder_world).normalized();
      Vec3 thorax_forward = thorax * Vec3::UnitZ();
      thorax_forward -= thorax_forward.dot(arm_direction) * arm_direction;
      thorax_forward.normalize();
      const double bend = elbow + 0.5 * std::max(0.0, swing);
      const Vec3 fore_direction = std::cos(bend) * arm_direction + std::sin(bend) * thorax_forward;
      const Vec3 fore_rest = arm_world * offset(c.hand).normalized();
      const Quat fore_world =
          (Quat::FromTwoVectors(fore_rest, fore_direction) * arm_world).normalized();
      rotation(c.arm) = (shoulder_world.conjugate() * arm_world).normalized();
      rotation(c.fore_arm) = (arm_world.conjugate() * fore_world).normalized();
    }
  }

  const record::ActorRecord& actor;
  const Skeleton& skeleton;
  const world::World& world;
  const PoseConfig config;
  const Joints joints;
  // Referenced by the tracks: declared before them.
  const FootModel left_model;
  const FootModel right_model;
  const FootTrack left_track;
  const FootTrack right_track;
  const SupportTrack support;
  double scale = 1.0;
  double thigh = 0.0;
  double shank = 0.0;
  double reach = 0.0;
  double nominal_stance_s = 0.0;
  double arm_swing = 0.0;
  double elbow = 0.0;
  int frames = 1;
  int give_way_half = 1;  // [frames]
  int stance_half = 1;    // [frames]
  int reach_frames = 2;   // [frames]
  // The support states of the latest frames read, a ring of 2 * reach_frames + 2.
  std::vector<FrameState> cache;
  FrameState between;  // The support state of the last sample between frames.
};

PoseSampler::PoseSampler(const record::ActorRecord& actor, const Skeleton& skeleton,
                         const world::World& world, const PoseConfig& config)
    : impl_(std::make_unique<Impl>(actor, skeleton, world, config)) {}
PoseSampler::PoseSampler(PoseSampler&&) noexcept = default;
PoseSampler& PoseSampler::operator=(PoseSampler&&) noexcept = default;
PoseSampler::~PoseSampler() = default;

int PoseSampler::frame_count() const { return impl_->frames; }
double PoseSampler::fps() const { return impl_->config.fps; }
double PoseSampler::duration_s() const { return (impl_->frames - 1) / impl_->config.fps; }

void PoseSampler::SampleFrame(int frame, Pose* out) {
  TAUWALK_ASSERT(out != nullptr && frame >= 0 && frame < impl_->frames);
  impl_->Sample(static_cast<double>(frame), out);
}

void PoseSampler::SampleAt(double t_s, Pose* out) {
  TAUWALK_ASSERT(out != nullptr && std::isfinite(t_s));
  impl_->Sample(std::clamp(t_s * impl_->config.fps, 0.0, static_cast<double>(impl_->frames - 1)),
                out);
}

Clip SynthesizeClip(const record::ActorRecord& actor, const Skeleton& skeleton,
                    const world::World& world, const PoseConfig& config) {
  PoseSampler sampler(actor, skeleton, world, config);
  Clip clip;
  clip.fps = config.fps;
  clip.frames.resize(static_cast<std::size_t>(sampler.frame_count()));
  // In order: each frame works out one new support state, the rest come from the sampler's cache.
  for (int i = 0; i < sampler.frame_count(); ++i) {
    sampler.SampleFrame(i, &clip.frames[static_cast<std::size_t>(i)]);
  }
  return clip;
}

}  // namespace tauwalk::animation
