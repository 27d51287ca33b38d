#include "tauwalk/eval/animation_metrics.h"
#include "tauwalk/core/statistics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <tuple>
#include <utility>

namespace tauwalk::eval {
namespace {

using animation::Clip;
using animation::Skeleton;
using record::ActorRecord;
using record::Footstep;

constexpr double kRadToDeg = 180.0 / kPi;
// Steps left out at each end of a walk, as in eval/metrics.cc: the start accelerates from standing
// and the stop brings the feet together.
constexpr int kStartSteps = 2;
constexpr int kStopSteps = 2;
// Below this a vector has no direction. [m]
constexpr double kMinLengthM = 1e-9;
// Slack when turning a time into frame indices, so a time that falls on a frame keeps it. [frames]
constexpr double kFrameSlack = 1e-6;
// bvhcheck.py's rest height: sorted[n / kRestPercentileDivisor], the 2nd percentile.
constexpr std::size_t kRestPercentileDivisor = 50;

// The points of one leg, as indices into the forward-kinematics output (joints, then end sites).
struct Leg {
  int up_leg = -1;
  int knee = -1;
  int ankle = -1;
  int ball = -1;
  int toe = -1;  // the ToeBase end site
  bool ok() const { return up_leg >= 0 && knee >= 0 && ankle >= 0 && ball >= 0 && toe >= 0; }
};

// The index of joint `j`'s end site in the forward-kinematics output, or -1.
int EndSiteIndex(const Skeleton& skeleton, int j) {
  if (j < 0 || !skeleton.joints[j].has_end_site) return -1;
  int k = static_cast<int>(skeleton.joints.size());
  for (int i = 0; i < j; ++i) k += skeleton.joints[i].has_end_site ? 1 : 0;
  return k;
}

Leg FindLeg(const Skeleton& skeleton, const std::string& side) {
  Leg leg;
  leg.up_leg = skeleton.Find(side + "UpLeg");
  leg.knee = skeleton.Find(side + "Leg");
  leg.ankle = skeleton.Find(side + "Foot");
  leg.ball = skeleton.Find(side + "ToeBase");
  leg.toe = EndSiteIndex(skeleton, leg.ball);
  return leg;
}

// Angle between two vectors; 0 when either has no direction. [deg]
double AngleDeg(const Vec3& a, const Vec3& b) {
  const double na = a.norm();
  const double nb = b.norm();
  if (na < kMinLengthM || nb < kMinLengthM) return 0.0;
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0)) * kRadToDeg;
}

double KneeFlexion(const Vec3& hip, const Vec3& knee, const Vec3& ankle) {
  return 180.0 - AngleDeg(hip - knee, ankle - knee);
}

// The thigh from the downward vertical in the plane along the pelvis' heading; positive forward.
double HipAngle(const Vec3& hip, const Vec3& knee, const animation::Quat& pelvis) {
  Vec3 forward = pelvis * Vec3::UnitZ();
  forward.y() = 0.0;
  forward = forward.norm() > kMinLengthM ? Vec3(forward.normalized()) : Vec3(Vec3::UnitZ());
  const Vec3 thigh = knee - hip;
  return std::atan2(thigh.dot(forward), -thigh.y()) * kRadToDeg;
}

Vec2 Ground(const Vec3& p) { return {p.x(), p.z()}; }

// Every frame posed once: positions of joints and end sites, and the pelvis' world rotation.
struct Posed {
  std::vector<std::vector<Vec3>> positions;
  std::vector<animation::Quat> pelvis;
  int frames() const { return static_cast<int>(positions.size()); }
};

Posed PoseAll(const Skeleton& skeleton, const Clip& clip) {
  Posed posed;
  posed.positions.resize(clip.frames.size());
  posed.pelvis.reserve(clip.frames.size());
  std::vector<animation::Quat> rotations;
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    animation::ForwardKinematics(skeleton, clip.frames[f], posed.positions[f], rotations);
    posed.pelvis.push_back(rotations.empty() ? animation::Quat::Identity() : rotations[0]);
  }
  return posed;
}

// The 2nd-percentile height of point `k` over the clip.
double RestHeight(const Posed& posed, int k) {
  std::vector<double> heights;
  heights.reserve(posed.positions.size());
  for (const std::vector<Vec3>& p : posed.positions) heights.push_back(p[k].y());
  const auto at =
      heights.begin() + static_cast<std::ptrdiff_t>(heights.size() / kRestPercentileDivisor);
  std::nth_element(heights.begin(), at, heights.end());
  return *at;
}

// The frames whose times lie in [t0, t1], clamped to the clip; empty (first > last) when none.
struct FrameSpan {
  int first = 0;
  int last = -1;
};
FrameSpan Frames(double t0, double t1, double fps, int frames) {
  FrameSpan span;
  span.first = std::max(static_cast<int>(std::ceil(t0 * fps - kFrameSlack)), 0);
  span.last = std::min(static_cast<int>(std::floor(t1 * fps + kFrameSlack)), frames - 1);
  return span;
}

int NearestFrame(double t, double fps, int frames) {
  return std::clamp(static_cast<int>(std::lround(t * fps)), 0, frames - 1);
}

// Per side, what every frame shows of that leg.
struct LegTrack {
  Leg leg;
  double ball_rest = 0.0;
  double toe_rest = 0.0;
  double ankle_rest = 0.0;
  double ankle_rest_angle = 0.0;              // shank-to-foot angle in the rest pose [deg]
  std::vector<bool> planted;                  // the ball within kContactHeightM of rest
  std::vector<std::pair<int, int>> contacts;  // first and last frame of each contact
  std::vector<double> knee;                   // flexion [deg]
  std::vector<double> hip;                    // hip angle [deg]
  std::vector<double> ankle;                  // plantarflexion [deg]
};

LegTrack TrackLeg(const Skeleton& skeleton, const Posed& posed, const std::string& side) {
  LegTrack track;
  track.leg = FindLeg(skeleton, side);
  const Leg& leg = track.leg;
  if (!leg.ok() || posed.frames() == 0) return track;
  track.ball_rest = RestHeight(posed, leg.ball);
  track.toe_rest = RestHeight(posed, leg.toe);
  track.ankle_rest = RestHeight(posed, leg.ankle);
  // At rest every local rotation is identity, so world directions are the offsets themselves.
  const Vec3 rest_shank = -skeleton.joints[leg.ankle].offset;
  const Vec3 rest_foot = skeleton.joints[leg.ball].offset;
  track.ankle_rest_angle = AngleDeg(rest_shank, rest_foot);

  const int n = posed.frames();
  track.planted.resize(n);
  track.knee.resize(n);
  track.hip.resize(n);
  track.ankle.resize(n);
  for (int f = 0; f < n; ++f) {
    const std::vector<Vec3>& p = posed.positions[f];
    track.planted[f] = p[leg.ball].y() < track.ball_rest + kContactHeightM;
    track.knee[f] = KneeFlexion(p[leg.up_leg], p[leg.knee], p[leg.ankle]);
    track.hip[f] = HipAngle(p[leg.up_leg], p[leg.knee], posed.pelvis[f]);
    track.ankle[f] =
        AngleDeg(p[leg.knee] - p[leg.ankle], p[leg.ball] - p[leg.ankle]) - track.ankle_rest_angle;
  }
  for (int f = 0; f < n;) {
    if (!track.planted[f]) {
      ++f;
      continue;
    }
    int g = f;
    while (g + 1 < n && track.planted[g + 1]) ++g;
    track.contacts.emplace_back(f, g);
    f = g + 1;
  }
  return track;
}

// Ball travel over a contact while within kSkateHeightM of its rest height. [mm]
double ContactSkateMm(const Posed& posed, const LegTrack& track, int a, int b) {
  const int ball = track.leg.ball;
  const double ground = track.ball_rest + kSkateHeightM;
  double travel = 0.0;
  for (int f = a; f < b; ++f) {
    const Vec3& p0 = posed.positions[f][ball];
    const Vec3& p1 = posed.positions[f + 1][ball];
    if (p0.y() < ground && p1.y() < ground) travel += (Ground(p1) - Ground(p0)).norm();
  }
  return 1000.0 * travel;
}

void MeasureContacts(const Posed& posed, const std::array<LegTrack, 2>& legs, AnimationMetrics& m) {
  std::vector<double> skate;
  std::vector<double> stance;
  std::vector<double> double_support;
  for (int s = 0; s < 2; ++s) {
    const LegTrack& track = legs[s];
    const LegTrack& other = legs[1 - s];
    for (const auto& [a, b] : track.contacts) skate.push_back(ContactSkateMm(posed, track, a, b));
    if (other.planted.empty()) continue;
    for (std::size_t c = 0; c + 1 < track.contacts.size(); ++c) {
      const int a0 = track.contacts[c].first;
      const int b0 = track.contacts[c].second;
      const int a1 = track.contacts[c + 1].first;
      const double cycle = a1 - a0;
      stance.push_back((b0 - a0 + 1) / cycle);
      int both = 0;
      for (int f = a0; f < a1; ++f) both += (track.planted[f] && other.planted[f]) ? 1 : 0;
      double_support.push_back(both / cycle);
    }
  }
  m.contacts_left = static_cast<int>(legs[0].contacts.size());
  m.contacts_right = static_cast<int>(legs[1].contacts.size());
  m.skate_mm = Summarize(skate);
  m.stance_fraction = Median(std::move(stance));
  m.double_support_fraction = Median(std::move(double_support));
}

// The normal steps (indices into footsteps) and, for every footstep, when its stance ends: that
// foot's next lift-off, or `end_s`.
struct StepPlan {
  std::vector<int> normal;
  std::vector<double> stance_end_s;
};

StepPlan PlanSteps(const ActorRecord& actor, double end_s) {
  const std::vector<Footstep>& steps = actor.footsteps;
  std::vector<int> order(steps.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return steps[a].land_s < steps[b].land_s; });
  StepPlan plan;
  plan.stance_end_s.assign(steps.size(), end_s);
  double next_lift[2] = {end_s, end_s};
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    double& lift = next_lift[static_cast<int>(steps[*it].foot)];
    plan.stance_end_s[*it] = std::max(lift, steps[*it].land_s);
    lift = steps[*it].lift_s;
  }
  const int n = static_cast<int>(order.size());
  int first = kStartSteps;
  int last = n - 1 - kStopSteps;
  if (first > last) {
    first = 0;
    last = n - 1;
  }
  for (int k = first; k <= last; ++k) {
    if (!steps[order[k]].crossing) plan.normal.push_back(order[k]);
  }
  return plan;
}

void MeasureNormalSteps(const Posed& posed, const std::array<LegTrack, 2>& legs,
                        const ActorRecord& actor, double fps, AnimationMetrics& m) {
  const int n = posed.frames();
  const double end_s = n > 0 ? (n - 1) / fps : 0.0;
  const StepPlan plan = PlanSteps(actor, end_s);
  std::vector<double> knee_swing, knee_loading, hip_max, hip_min, ankle_off, mtc;
  double knee_speed = 0.0;
  for (int i : plan.normal) {
    const Footstep& step = actor.footsteps[i];
    const LegTrack& track = legs[static_cast<int>(step.foot)];
    if (!track.leg.ok() || n == 0) continue;
    ++m.normal_steps;
    const double swing_s = step.land_s - step.lift_s;
    const double stance_s = plan.stance_end_s[i] - step.land_s;
    const std::vector<double>& knee = track.knee;

    const FrameSpan swing = Frames(step.lift_s, step.land_s, fps, n);
    if (swing.first <= swing.last) {
      knee_swing.push_back(
          *std::max_element(knee.begin() + swing.first, knee.begin() + swing.last + 1));
    }
    const FrameSpan loading =
        Frames(step.land_s, step.land_s + kLoadingFraction * stance_s, fps, n);
    if (loading.first <= loading.last) {
      knee_loading.push_back(
          *std::max_element(knee.begin() + loading.first, knee.begin() + loading.last + 1));
    }
    const FrameSpan cycle = Frames(step.lift_s, plan.stance_end_s[i], fps, n);
    if (cycle.first <= cycle.last) {
      const auto [lo, hi] =
          std::minmax_element(track.hip.begin() + cycle.first, track.hip.begin() + cycle.last + 1);
      hip_min.push_back(*lo);
      hip_max.push_back(*hi);
      for (int f = cycle.first + 1; f <= cycle.last; ++f) {
        knee_speed = std::max(knee_speed, std::abs(knee[f] - knee[f - 1]) * fps);
      }
    }
    ankle_off.push_back(track.ankle[NearestFrame(step.lift_s, fps, n)]);
    const FrameSpan middle =
        Frames(step.lift_s + kMtcBegin * swing_s, step.lift_s + kMtcEnd * swing_s, fps, n);
    if (middle.first <= middle.last) {
      double lowest = std::numeric_limits<double>::infinity();
      for (int f = middle.first; f <= middle.last; ++f) {
        const std::vector<Vec3>& p = posed.positions[f];
        lowest = std::min({lowest, p[track.leg.ball].y() - track.ball_rest,
                           p[track.leg.toe].y() - track.toe_rest});
      }
      mtc.push_back(lowest);
    }
  }
  m.knee_swing_peak_deg = Median(std::move(knee_swing));
  m.knee_loading_peak_deg = Median(std::move(knee_loading));
  m.hip_flexion_max_deg = Median(std::move(hip_max));
  m.hip_angle_min_deg = Median(std::move(hip_min));
  m.ankle_toe_off_plantarflexion_deg = Median(std::move(ankle_off));
  m.min_toe_clearance_m = Median(std::move(mtc));
  m.knee_speed_max_deg_per_s = knee_speed;
}

// The lowest sole height of the foot points over `o` during footstep `index`'s swing, minus the
// obstacle's height; nothing when no point passed over it.
std::optional<double> PosedClearance(const Posed& posed, const std::array<LegTrack, 2>& legs,
                                     const ActorRecord& actor, int index, double fps,
                                     const world::Obstacle& o) {
  if (index < 0 || index >= static_cast<int>(actor.footsteps.size())) return std::nullopt;
  const Footstep& step = actor.footsteps[index];
  const LegTrack& track = legs[static_cast<int>(step.foot)];
  if (!track.leg.ok()) return std::nullopt;
  const std::array<std::pair<int, double>, 3> points = {{{track.leg.ankle, track.ankle_rest},
                                                         {track.leg.ball, track.ball_rest},
                                                         {track.leg.toe, track.toe_rest}}};
  std::optional<double> lowest;
  const FrameSpan swing = Frames(step.lift_s, step.land_s, fps, posed.frames());
  for (int f = swing.first; f <= swing.last; ++f) {
    for (const auto& [k, rest] : points) {
      const Vec3& p = posed.positions[f][k];
      if (!world::Contains(o, Ground(p))) continue;
      const double clearance = p.y() - rest - o.height;
      lowest = std::min(lowest.value_or(clearance), clearance);
    }
  }
  return lowest;
}

void MeasureCrossings(const Posed& posed, const std::array<LegTrack, 2>& legs,
                      const ActorRecord& actor, const world::World& world, double fps,
                      AnimationMetrics& m) {
  std::vector<double> lead, trail;
  for (const record::Crossing& c : actor.crossings) {
    if (!c.obstacle.valid() || c.obstacle.index() >= world.obstacles().size()) continue;
    const world::Obstacle& o = world.obstacle(c.obstacle);
    PosedCrossing posed_crossing;
    posed_crossing.obstacle = o.name;
    posed_crossing.obstacle_height_m = o.height;
    posed_crossing.lead_clearance_m = PosedClearance(posed, legs, actor, c.lead_step, fps, o);
    posed_crossing.trail_clearance_m = PosedClearance(posed, legs, actor, c.trail_step, fps, o);
    if (posed_crossing.lead_clearance_m) lead.push_back(*posed_crossing.lead_clearance_m);
    if (posed_crossing.trail_clearance_m) trail.push_back(*posed_crossing.trail_clearance_m);
    m.crossings.push_back(std::move(posed_crossing));
  }
  m.lead_clearance_m = Summarize(lead);
  m.trail_clearance_m = Summarize(trail);
}

std::vector<std::string> PointNames(const Skeleton& skeleton) {
  std::vector<std::string> names;
  for (const animation::Joint& j : skeleton.joints) names.push_back(j.name);
  for (const animation::Joint& j : skeleton.joints) {
    if (j.has_end_site) names.push_back(j.name + "_end");
  }
  return names;
}

void FindJointsInside(const Skeleton& skeleton, const Posed& posed, const world::World& world,
                      double fps, AnimationMetrics& m) {
  const std::vector<std::string> names = PointNames(skeleton);
  // (obstacle, point) -> the open episode: its index in joints_inside and its last frame.
  std::map<std::pair<std::uint32_t, int>, std::pair<std::size_t, int>> open;
  std::vector<ObstacleId> candidates;
  for (int f = 0; f < posed.frames(); ++f) {
    const std::vector<Vec3>& p = posed.positions[f];
    for (int k = 0; k < static_cast<int>(p.size()) && k < static_cast<int>(names.size()); ++k) {
      const Vec2 ground = Ground(p[k]);
      world.QueryDisc(ground, 0.0, candidates);
      for (ObstacleId id : candidates) {
        const world::Obstacle& o = world.obstacle(id);
        if (p[k].y() >= o.height || !world::Contains(o, ground)) continue;
        const double depth = std::min(o.height - p[k].y(), world::DepthInside(o, ground));
        if (!(depth > 0.0)) continue;
        const auto key = std::make_pair(id.index(), k);
        const auto it = open.find(key);
        if (it != open.end() && it->second.second == f - 1) {
          JointInside& episode = m.joints_inside[it->second.first];
          episode.depth_m = std::max(episode.depth_m, depth);
          it->second.second = f;
          continue;
        }
        open[key] = {m.joints_inside.size(), f};
        m.joints_inside.push_back({o.name, names[k], f, f / fps, depth});
      }
    }
  }
  std::stable_sort(m.joints_inside.begin(), m.joints_inside.end(),
                   [](const JointInside& a, const JointInside& b) {
                     return std::tie(a.frame, a.obstacle, a.joint) <
                            std::tie(b.frame, b.obstacle, b.joint);
                   });
}

}  // namespace

AnimationMetrics MeasureAnimation(const Skeleton& skeleton, const Clip& clip,
                                  const ActorRecord& actor, const world::World& world) {
  AnimationMetrics m;
  m.frames = static_cast<int>(clip.frames.size());
  m.fps = clip.fps;
  if (m.frames == 0 || !(clip.fps > 0.0)) return m;
  const Posed posed = PoseAll(skeleton, clip);
  const std::array<LegTrack, 2> legs = {TrackLeg(skeleton, posed, "Left"),
                                        TrackLeg(skeleton, posed, "Right")};
  static_assert(static_cast<int>(record::Foot::kLeft) == 0 &&
                static_cast<int>(record::Foot::kRight) == 1);
  if (legs[0].leg.ok() && legs[1].leg.ok()) {
    double lowest = std::numeric_limits<double>::infinity();
    for (const LegTrack& track : legs) {
      lowest = std::min(lowest, *std::min_element(track.knee.begin(), track.knee.end()));
    }
    m.knee_min_deg = lowest;
    MeasureContacts(posed, legs, m);
    MeasureNormalSteps(posed, legs, actor, clip.fps, m);
    MeasureCrossings(posed, legs, actor, world, clip.fps, m);
  }
  FindJointsInside(skeleton, posed, world, clip.fps, m);
  return m;
}

}  // namespace tauwalk::eval
