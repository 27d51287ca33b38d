#include "tauwalk/animation/pose_synthesis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/external_data.h"
#include "tauwalk/animation/skeleton.h"
#include "tauwalk/io/bvh.h"
#include "tauwalk/scene/builtin_scenes.h"
#include "tauwalk/scene/scene_loader.h"
#include "tauwalk/sim/simulation.h"

namespace tauwalk::animation {
namespace {

// A planted foot's ball moves less than this while on the ground (the figure). [m]
constexpr double kSkateLimitM = 0.001;
// Feet found where the footsteps put them, after a BVH round trip. [m]
constexpr double kFootstepToleranceM = 0.01;
struct Animated {
  scene::SceneDesc scene;
  std::shared_ptr<world::World> world;
  record::ActorRecord actor;
  Skeleton skeleton;
  Clip clip;
};

Animated Animate(const scene::SceneDesc& scene, const PoseConfig& config = {}) {
  Animated a;
  a.scene = scene;
  a.world = std::make_shared<world::World>(a.scene);
  a.actor = sim::Simulate(a.scene, *a.world).value().actors.front();
  a.skeleton = MakeSkeleton(a.actor.body);
  a.clip = SynthesizeClip(a.actor, a.skeleton, *a.world, config);
  return a;
}

Animated AnimateFile(const std::string& file) {
  return Animate(scene::LoadSceneFile(std::string(TAUWALK_SOURCE_DIR) + "/scenes/" + file).value());
}

std::vector<std::vector<Vec3>> Positions(const Skeleton& skeleton, const Clip& clip) {
  std::vector<std::vector<Vec3>> out(clip.frames.size());
  for (std::size_t i = 0; i < clip.frames.size(); ++i)
    ForwardKinematics(skeleton, clip.frames[i], out[i]);
  return out;
}

double KneeFlexionDeg(const Vec3& hip, const Vec3& knee, const Vec3& ankle) {
  const Vec3 a = (hip - knee).normalized(), b = (ankle - knee).normalized();
  return 180.0 - RadToDeg(std::acos(std::clamp(a.dot(b), -1.0, 1.0)));
}

// For every stance, the ball's horizontal travel while within 5 mm of its lowest height (as
// shared/tools/bvhcheck.py measures skate), and how far the flat foot's centre is from the
// footstep.
struct StanceCheck {
  double worst_skate_m = 0.0;
  double worst_centre_error_m = 0.0;
  int stances = 0;
};

StanceCheck CheckStances(const Animated& a, const std::vector<std::vector<Vec3>>& p) {
  StanceCheck check;
  const double fps = a.clip.fps;
  for (const char* side : {"Left", "Right"}) {
    const record::Foot foot =
        std::string(side) == "Left" ? record::Foot::kLeft : record::Foot::kRight;
    const int ankle = a.skeleton.Find(std::string(side) + "Foot");
    const int ball = a.skeleton.Find(std::string(side) + "ToeBase");
    double rest = 1e9;
    for (const auto& frame : p) rest = std::min(rest, frame[static_cast<std::size_t>(ball)].y());
    // Stances: from each landing of this foot to its next lift.
    std::vector<std::pair<double, double>> stances;
    std::vector<Vec2> centres;
    double from = 0.0;
    Vec2 centre = foot == record::Foot::kLeft ? a.actor.stance_left : a.actor.stance_right;
    for (const record::Footstep& s : a.actor.footsteps) {
      if (s.foot != foot) continue;
      stances.emplace_back(from, s.lift_s);
      centres.push_back(centre);
      from = s.land_s;
      centre = s.to;
    }
    stances.emplace_back(from, a.actor.time_s);
    centres.push_back(centre);
    for (std::size_t k = 0; k < stances.size(); ++k) {
      const int first = static_cast<int>(std::ceil(stances[k].first * fps));
      const int last = std::min(static_cast<int>(std::floor(stances[k].second * fps)),
                                static_cast<int>(p.size()) - 1);
      double skate = 0.0;
      for (int f = first; f < last; ++f) {
        const Vec3& b0 = p[static_cast<std::size_t>(f)][static_cast<std::size_t>(ball)];
        const Vec3& b1 = p[static_cast<std::size_t>(f + 1)][static_cast<std::size_t>(ball)];
        if (b0.y() < rest + 0.005 && b1.y() < rest + 0.005) {
          skate += std::hypot(b1.x() - b0.x(), b1.z() - b0.z());
        }
        // Foot flat: ankle and ball at their rest heights; the centre is then exactly the footstep.
        const Vec3& an = p[static_cast<std::size_t>(f)][static_cast<std::size_t>(ankle)];
        if (b0.y() < rest + 1e-6 && std::abs(an.y() - a.actor.body.ankle_height) < 1e-6) {
          const Vec2 c(0.5 * (an.x() + b0.x()), 0.5 * (an.z() + b0.z()));
          check.worst_centre_error_m =
              std::max(check.worst_centre_error_m, (c - centres[k]).norm());
        }
      }
      check.worst_skate_m = std::max(check.worst_skate_m, skate);
      ++check.stances;
    }
  }
  return check;
}

TEST(PoseSynthesisTest, PlantedFeetStayOnTheirFootstepsWithoutSkate) {
  for (const char* file : {"can.json", "hose.json", "letter_box.json", "close_cans.json"}) {
    SCOPED_TRACE(file);
    const Animated a = AnimateFile(file);
    const StanceCheck check = CheckStances(a, Positions(a.skeleton, a.clip));
    EXPECT_GT(check.stances, 10);
    EXPECT_LT(check.worst_skate_m, kSkateLimitM);
    EXPECT_LT(check.worst_centre_error_m, 1e-6);
  }
}

TEST(PoseSynthesisTest, FeetAreWhereTheFootstepsPutThemAfterABvhRoundTrip) {
  const Animated a = Animate(scene::StreetScene());
  const Result<io::BvhAnimation> read = io::ParseBvh(io::BvhToText(a.skeleton, a.clip));
  ASSERT_TRUE(read.ok());
  Animated round = a;
  round.skeleton = read->skeleton;
  round.clip = read->clip;
  const StanceCheck check = CheckStances(round, Positions(round.skeleton, round.clip));
  EXPECT_LT(check.worst_centre_error_m, kFootstepToleranceM);
  EXPECT_LT(check.worst_skate_m, kSkateLimitM);
}

// Knee flexion of each leg at every frame. [deg]
std::vector<std::vector<double>> KneeFlexion(const Animated& a) {
  const auto p = Positions(a.skeleton, a.clip);
  std::vector<std::vector<double>> out;
  for (const char* side : {"Left", "Right"}) {
    const auto hip = static_cast<std::size_t>(a.skeleton.Find(std::string(side) + "UpLeg"));
    const auto knee = static_cast<std::size_t>(a.skeleton.Find(std::string(side) + "Leg"));
    const auto ankle = static_cast<std::size_t>(a.skeleton.Find(std::string(side) + "Foot"));
    std::vector<double>& leg = out.emplace_back();
    for (const auto& frame : p)
      leg.push_back(KneeFlexionDeg(frame[hip], frame[knee], frame[ankle]));
  }
  return out;
}

TEST(PoseSynthesisTest, LegsNeverHyperextend) {
  const Animated a = Animate(scene::StreetScene());
  for (const std::vector<double>& leg : KneeFlexion(a)) {
    EXPECT_GT(*std::min_element(leg.begin(), leg.end()), 1.0);
  }
}

TEST(PoseSynthesisTest, NoJointPassesThroughAnObstacle) {
  for (const char* file : {"can.json", "hose.json", "rail_body_scaled.json", "threshold.json"}) {
    SCOPED_TRACE(file);
    const Animated a = AnimateFile(file);
    const auto p = Positions(a.skeleton, a.clip);
    for (std::size_t f = 0; f < p.size(); ++f) {
      for (const Vec3& joint : p[f]) {
        for (const world::Obstacle& o : a.world->obstacles()) {
          if (world::Contains(o, Vec2(joint.x(), joint.z()))) {
            EXPECT_GT(joint.y(), o.height) << o.name << " frame " << f;
          }
        }
      }
    }
  }
}

TEST(PoseSynthesisTest, TheHeadGlancesDownBeforeACrossing) {
  const Animated a = AnimateFile("can.json");
  const int head = a.skeleton.Find("Head");
  ASSERT_FALSE(a.actor.crossings.empty());
  const double lift =
      a.actor.footsteps[static_cast<std::size_t>(a.actor.crossings[0].lead_step)].lift_s;
  const auto pitch_at = [&](double t) {
    const Quat& q = a.clip.frames[static_cast<std::size_t>(std::lround(t * a.clip.fps))]
                        .rotations[static_cast<std::size_t>(head)];
    return RadToDeg(2.0 * std::asin(std::clamp(q.x(), -1.0, 1.0)));
  };
  EXPECT_GT(pitch_at(lift - a.actor.body.step_time), 10.0);  // about a step before: looking down
  EXPECT_LT(std::abs(pitch_at(1.0)), 1.0);                   // early on: looking ahead
}

// The reference checker reads our BVH, runs its own forward kinematics, and measures skate,
// contacts, crossings and penetrations.
TEST(PoseSynthesisTest, ReferenceCheckerFindsNoSkateAndHumanCrossings) {
  const std::filesystem::path tool = test_support::ReferenceChecker("bvhcheck.py");
  if (!std::filesystem::exists(tool)) GTEST_SKIP() << test_support::NoReferenceChecker(tool);
  // The checker finds a swing over an obstacle from foot points inside its footprint, frame by
  // frame. At 60 fps a trail foot at full swing speed (~4.5 m/s) moves 7.5 cm a frame and can step
  // across the 3 cm hose between two frames unseen; 120 fps samples every foot point within it.
  PoseConfig fine;
  fine.fps = 120.0;
  const Animated a = Animate(scene::StreetScene(), fine);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tauwalk_bvhcheck";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "walker.bvh") << io::BvhToText(a.skeleton, a.clip);
  std::ofstream(dir / "scene.json") << scene::SceneToJson(a.scene);
  const std::string command = "python3 " + tool.string() + " " + (dir / "walker.bvh").string() +
                              " " + (dir / "scene.json").string();
  std::string out;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
    pclose(pipe);
  }
  std::filesystem::remove_all(dir);
  const nlohmann::json r = nlohmann::json::parse(out, nullptr, false);
  ASSERT_FALSE(r.is_discarded()) << out;
  EXPECT_LT(r["skate_mm_max"].get<double>(), 1.0);
  // One contact per stance: footsteps plus the standing start, split over the two feet.
  const int contacts = r["contacts"]["Left"].get<int>() + r["contacts"]["Right"].get<int>();
  EXPECT_EQ(contacts, static_cast<int>(a.actor.footsteps.size()) + 2);
  EXPECT_TRUE(r["penetrations"].empty()) << r["penetrations"].dump();
  EXPECT_EQ(r["torso_hits"].get<int>(), 0);
  EXPECT_LT(r["goal_distance_m"].get<double>(), 0.3);
  ASSERT_EQ(r["crossings"].size(), 4u);
  for (const nlohmann::json& c : r["crossings"]) {
    SCOPED_TRACE(c["obstacle"].get<std::string>());
    EXPECT_NEAR(c["lead"]["fraction"].get<double>(), 0.80, 0.05);
    EXPECT_NEAR(c["trail"]["fraction"].get<double>(), 0.35, 0.05);
    EXPECT_GT(c["lead"]["clearance_m"].get<double>(), 0.14);
    EXPECT_GT(c["trail"]["clearance_m"].get<double>(), 0.12);
  }
}

}  // namespace
}  // namespace tauwalk::animation
