#include "tauwalk/animation/skeleton.h"

#include <string>
#include <utility>

#include "tauwalk/core/assert.h"

namespace tauwalk::animation {
namespace {

// Winter's anthropometry (Drillis & Contini), human-locomotion-data.md section 4, as ratios of
// standing height H. Those the body does not carry live here: the skeleton is their only user.
constexpr double kChinHeightRatio = 0.870;  // Head joint: the head (0.130 H) spans chin to vertex.
constexpr double kUpperArmRatio = 0.186;
constexpr double kForearmRatio = 0.146;
constexpr double kHandRatio = 0.108;
// Where the clavicle (LeftShoulder) starts, as a fraction of half the shoulder width. Not in the
// table: it only has to sit between the spine and the shoulder so that retargeting tools see a
// clavicle.
constexpr double kClavicleStartFraction = 0.2;
// The ball of the foot (ToeBase) sits a third of the ankle height above the ground: the metatarsal
// heads are just above the sole, the ankle centre well above it.
constexpr double kBallHeightOfAnkle = 1.0 / 3.0;
// Distance between the hip-joint centres, as a ratio of H. The table's hip width (0.191 H) is the
// breadth over the greater trochanters; the joint centres lie about half of that apart, which keeps
// the legs from angling inward to feet a step width (0.057 H) apart.
constexpr double kHipJointSpacingRatio = 0.10;

class Builder {
 public:
  int Add(std::string name, int parent, const Vec3& offset) {
    TAUWALK_ASSERT(parent < static_cast<int>(skeleton_.joints.size()));
    Joint joint;
    joint.name = std::move(name);
    joint.parent = parent;
    joint.offset = offset;
    skeleton_.joints.push_back(std::move(joint));
    return static_cast<int>(skeleton_.joints.size()) - 1;
  }
  void EndSite(int joint, const Vec3& offset) {
    skeleton_.joints[joint].end_site = offset;
    skeleton_.joints[joint].has_end_site = true;
  }
  Skeleton Take() { return std::move(skeleton_); }

 private:
  Skeleton skeleton_;
};

}  // namespace

int Skeleton::Find(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Skeleton MakeSkeleton(const body::Body& body) {
  const double h = body.height;
  const double foot = body.foot_length;
  const double hips_y = body.leg_length;
  const double shoulder_y = body::kShoulderHeightRatio * h;
  const double chin_y = kChinHeightRatio * h;
  const double half_shoulders = 0.5 * body.shoulder_width;
  const double ball_y = kBallHeightOfAnkle * body.ankle_height;
  // The foot centre (midpoint of ankle and ball, what footsteps refer to) is then
  // 0.5 (kBall - kAnkle) F ahead of the ankle, and the toe tip 1 - kBall of F ahead of the ball.
  const double ankle_to_ball = (body::kBallFromHeelRatio - body::kAnkleFromHeelRatio) * foot;
  const double ball_to_toe = (1.0 - body::kBallFromHeelRatio) * foot;

  Builder b;
  const int hips = b.Add("Hips", -1, {0.0, hips_y, 0.0});
  // Four equal spine segments from the hips to the base of the neck at shoulder height.
  const double spine_step = (shoulder_y - hips_y) / 4.0;
  const int spine = b.Add("Spine", hips, {0.0, spine_step, 0.0});
  const int spine1 = b.Add("Spine1", spine, {0.0, spine_step, 0.0});
  const int spine2 = b.Add("Spine2", spine1, {0.0, spine_step, 0.0});
  const int neck = b.Add("Neck", spine2, {0.0, spine_step, 0.0});
  const int head = b.Add("Head", neck, {0.0, chin_y - shoulder_y, 0.0});
  b.EndSite(head, {0.0, h - chin_y, 0.0});

  // Arms: T-pose, so the arm lengths read directly off the offsets. Left is +X.
  for (const double side : {1.0, -1.0}) {
    const std::string prefix = side > 0.0 ? "Left" : "Right";
    const double clavicle_x = kClavicleStartFraction * half_shoulders;
    const int shoulder = b.Add(prefix + "Shoulder", spine2, {side * clavicle_x, spine_step, 0.0});
    const int arm =
        b.Add(prefix + "Arm", shoulder, {side * (half_shoulders - clavicle_x), 0.0, 0.0});
    const int forearm = b.Add(prefix + "ForeArm", arm, {side * kUpperArmRatio * h, 0.0, 0.0});
    const int hand = b.Add(prefix + "Hand", forearm, {side * kForearmRatio * h, 0.0, 0.0});
    b.EndSite(hand, {side * kHandRatio * h, 0.0, 0.0});
  }

  // Legs straight down from the hip joints; feet flat, pointing along +Z.
  for (const double side : {1.0, -1.0}) {
    const std::string prefix = side > 0.0 ? "Left" : "Right";
    const int up_leg = b.Add(prefix + "UpLeg", hips, {side * 0.5 * kHipJointSpacingRatio * h, 0.0, 0.0});
    const int leg = b.Add(prefix + "Leg", up_leg, {0.0, body.knee_height - hips_y, 0.0});
    const int ankle = b.Add(prefix + "Foot", leg, {0.0, body.ankle_height - body.knee_height, 0.0});
    const int ball =
        b.Add(prefix + "ToeBase", ankle, {0.0, ball_y - body.ankle_height, ankle_to_ball});
    b.EndSite(ball, {0.0, 0.0, ball_to_toe});
  }
  return b.Take();
}

}  // namespace tauwalk::animation
