// ParseSteerSuiteCase and LoadSteerSuiteFile: the mapping of each element against hand-computed
// values, the deterministic placement of regions, the errors (with their lines), and every public
// SteerSuite case of the shared folder.
#include "tauwalk/scene/steersuite_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "scene/scene_test_util.h"
#include "support/external_data.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::scene {
namespace {

namespace fs = std::filesystem;

constexpr double kExact = 1e-12;  // values that only go through + − × ÷ of file numbers [m]
constexpr const char* kSource = "case.xml";

// The root, a header with these world bounds, then `body`.
std::string Case(const std::string& body, const std::string& world = "-100 100 -100 100") {
  std::istringstream in(world);
  double xmin = 0, xmax = 0, zmin = 0, zmax = 0;
  in >> xmin >> xmax >> zmin >> zmax;
  return "<SteerBenchTestCase xmlns=\"http://www.magix.ucla.edu/steerbench\">\n"
         "  <header>\n"
         "    <version>1.0</version>\n"
         "    <name>test-case</name>\n"
         "    <worldBounds><xmin>" +
         std::to_string(xmin) + "</xmin><xmax>" + std::to_string(xmax) +
         "</xmax><ymin>0</ymin><ymax>0</ymax><zmin>" + std::to_string(zmin) + "</zmin><zmax>" +
         std::to_string(zmax) +
         "</zmax></worldBounds>\n"
         "  </header>\n" +
         body + "</SteerBenchTestCase>\n";
}

// An <agent> from (sx, sz) to (gx, gz).
std::string Agent(double sx, double sz, double gx, double gz, double speed = 1.3) {
  std::ostringstream out;
  out << "  <agent>\n"
         "    <name>A</name>\n"
         "    <initialConditions>\n"
         "      <radius>0.5</radius>\n"
         "      <position> <x>"
      << sx << "</x> <y>0</y> <z>" << sz
      << "</z> </position>\n"
         "      <direction> <x>1</x> <y>0</y> <z>0</z> </direction>\n"
         "      <speed>0</speed>\n"
         "    </initialConditions>\n"
         "    <goalSequence>\n"
         "      <seekStaticTarget>\n"
         "        <targetLocation> <x>"
      << gx << "</x> <y>0</y> <z>" << gz
      << "</z> </targetLocation>\n"
         "        <desiredSpeed>"
      << speed
      << "</desiredSpeed>\n"
         "        <timeDuration>1000.0</timeDuration>\n"
         "      </seekStaticTarget>\n"
         "    </goalSequence>\n"
         "  </agent>\n";
  return out.str();
}

// The 1-based line of the first occurrence of `needle` in `text`.
int LineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

SceneDesc Parsed(const std::string& text, const SteerSuiteOptions& options = {}) {
  Result<SceneDesc> scene = ParseSteerSuiteCase(text, kSource, options);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : test_support::Describe(scene.errors()));
  if (!scene.ok()) return {};
  return std::move(scene).value();
}

std::vector<Error> Errors(const std::string& text) {
  const Result<SceneDesc> scene = ParseSteerSuiteCase(text, kSource);
  EXPECT_FALSE(scene.ok()) << "parsed, but should not have:\n" << text;
  if (scene.ok()) return {};
  return scene.errors();
}

// Exactly one error, with this code and path, whose message contains each of `fragments`.
void ExpectOneError(const std::string& text, ErrorCode code, const std::string& path,
                    const std::vector<std::string>& fragments) {
  const std::vector<Error> errors = Errors(text);
  ASSERT_EQ(errors.size(), 1u) << test_support::Describe(errors);
  EXPECT_EQ(errors[0].code, code) << errors[0].ToString();
  EXPECT_EQ(errors[0].file, kSource);
  EXPECT_EQ(errors[0].path, path) << errors[0].ToString();
  for (const std::string& fragment : fragments) {
    EXPECT_NE(errors[0].message.find(fragment), std::string::npos)
        << "message \"" << errors[0].message << "\" lacks \"" << fragment << "\"";
  }
}

std::string Line(int line, const std::string& element) {
  return "line " + std::to_string(line) + ": <" + element + ">";
}

// --- Mapping ------------------------------------------------------------------------------------

TEST(SteerSuiteMapping, AxisAlignedBoxIsFootprintAndTop) {
  // simple-obstacle-2's box: x -1.98..-1, y 0..1, z -0.5..0.5.
  const SceneDesc scene = Parsed(Case(R"(
  <obstacle>
    <xmin>-1.98</xmin> <xmax>-1</xmax> <ymin>0</ymin> <ymax>1</ymax> <zmin>-0.5</zmin> <zmax>0.5</zmax>
  </obstacle>
)" + Agent(-0.7, -10, 0, 10)));
  EXPECT_EQ(scene.name, "test-case");
  ASSERT_EQ(scene.obstacles.size(), 1u);
  const ObstacleDesc& box = scene.obstacles[0];
  EXPECT_EQ(box.id, "box_0");
  EXPECT_EQ(box.shape, Shape::kBox);
  EXPECT_NEAR(box.center.x(), -1.49, kExact);  // (−1.98 + −1) / 2
  EXPECT_NEAR(box.center.y(), 0.0, kExact);    // (−0.5 + 0.5) / 2, z
  EXPECT_NEAR(box.size.x(), 0.98, kExact);     // −1 − −1.98
  EXPECT_NEAR(box.size.y(), 1.0, kExact);      // 0.5 − −0.5, z
  EXPECT_EQ(box.height, 1.0);                  // ymax
  EXPECT_EQ(box.yaw_deg, 0.0);
  // SteerSuite's map is known in advance: planned however narrow, being too tall to step over.
  ASSERT_TRUE(box.planned.has_value());
  EXPECT_TRUE(*box.planned);
}

TEST(SteerSuiteMapping, LowObstaclesAreMetOnTheWayNotPlanned) {
  // more/circle-obstacle-10's kind of box: 0.25 m tall.
  const SceneDesc scene = Parsed(Case(R"(
  <obstacle>
    <xmin>-1</xmin> <xmax>1</xmax> <ymin>0</ymin> <ymax>0.25</ymax> <zmin>-1</zmin> <zmax>1</zmax>
  </obstacle>
)" + Agent(-5, -10, -5, 10)));
  ASSERT_TRUE(scene.obstacles[0].planned.has_value());
  EXPECT_FALSE(*scene.obstacles[0].planned);  // 0.25 m < 0.4 L: stepped over when met
}

TEST(SteerSuiteMapping, OrientedBoxKeepsThetaYAsYaw) {
  // 2 m long (x), 0.5 m wide (z), 0.3 m tall, turned 30° about +Y, centred at (4, 1).
  const std::string box = R"(
  <orientedBoxObstacle>
    <thetaY>30</thetaY>
    <size> <x>2</x> <y>0.3</y> <z>0.5</z> </size>
    <position> <x>4</x> <y>0</y> <z>1</z> </position>
  </orientedBoxObstacle>
)";
  const SceneDesc scene = Parsed(Case(box + Agent(-5, -5, -5, 5)));
  ASSERT_EQ(scene.obstacles.size(), 1u);
  const ObstacleDesc& o = scene.obstacles[0];
  EXPECT_EQ(o.id, "box_0");
  EXPECT_EQ(o.center, Vec2(4, 1));
  EXPECT_EQ(o.size, Vec2(2, 0.5));
  EXPECT_EQ(o.height, 0.3);
  EXPECT_EQ(o.yaw_deg, 30.0);

  // SteerSuite's corner b, local (+1, −0.25), turned by rotateInXZPlane(θ = 30°):
  //   x = 1·cos30 + (−0.25)·sin30 = 0.741025,  z = −0.25·cos30 − 1·sin30 = −0.716506,
  // so (4.741025, 0.283494) in the world. tauwalk's yaw must put the same corner there.
  const Vec2 corner = o.center + RotateByYaw(Vec2(1.0, -0.25), DegToRad(o.yaw_deg));
  EXPECT_NEAR(corner.x(), 4.741025, 1e-6);
  EXPECT_NEAR(corner.y(), 0.283494, 1e-6);

  // And the validator's footprint agrees: (4.65, 0.35) is inside the box as SteerSuite turns it
  // (local 0.888, −0.238); its mirror in z, (4.65, 1.65), would be inside only if the sign were
  // flipped.
  const std::string inside = Case(box + Agent(4.65, 0.35, -5, 5));
  ExpectOneError(inside, ErrorCode::kInvalidScene, Line(LineOf(inside, "<agent>"), "agent"),
                 {"agent_0", "start [4.65, 0.35] is inside obstacle \"box_0\""});
  EXPECT_EQ(Parsed(Case(box + Agent(4.65, 1.65, -5, 5))).actors.size(), 1u);
}

TEST(SteerSuiteMapping, CircleIsCylinder) {
  // simple-1's circle: radius 2, height 5, at (0, 0, 5).
  const SceneDesc scene = Parsed(Case(R"(
  <circleObstacle>
    <radius>2</radius> <height>5</height>
    <position><x>0</x> <y>0</y> <z>5</z></position>
  </circleObstacle>
)" + Agent(-5, -5, -5, 5)));
  ASSERT_EQ(scene.obstacles.size(), 1u);
  const ObstacleDesc& c = scene.obstacles[0];
  EXPECT_EQ(c.id, "cylinder_0");
  EXPECT_EQ(c.shape, Shape::kCylinder);
  EXPECT_EQ(c.center, Vec2(0, 5));
  EXPECT_EQ(c.radius, 2.0);
  EXPECT_EQ(c.height, 5.0);
}

TEST(SteerSuiteMapping, AgentBecomesActorWithWaypointsAndGoal) {
  const SceneDesc scene = Parsed(Case(R"(
  <agent>
    <name>A</name>
    <initialConditions>
      <radius>0.5</radius>
      <position> <x>-1</x> <y>0</y> <z>2</z> </position>
      <direction> <x>0</x> <y>0</y> <z>-1</z> </direction>
      <speed>0</speed>
    </initialConditions>
    <goalSequence>
      <seekStaticTarget>
        <targetLocation> <x>9</x> <y>0</y> <z>15</z> </targetLocation>
        <desiredSpeed>1.1</desiredSpeed> <timeDuration>1000.0</timeDuration>
        <state>5</state>
        <Behaviour><SteeringAlgorithm>pprAI</SteeringAlgorithm></Behaviour>
      </seekStaticTarget>
      <seekStaticTarget>
        <targetLocation> <x>-10</x> <y>0</y> <z>35</z> </targetLocation>
        <desiredSpeed>1.3</desiredSpeed> <timeDuration>1000.0</timeDuration>
      </seekStaticTarget>
      <seekAxisAlignedBoxRegion>
        <targetLocation> <x>-1</x> <y>0</y> <z>60</z> </targetLocation>
        <desiredSpeed>1.3</desiredSpeed> <timeDuration>1000.0</timeDuration>
        <goalRegionBounds><xmin>-3</xmin><xmax>3</xmax><ymin>0</ymin><ymax>0</ymax><zmin>58</zmin><zmax>62</zmax></goalRegionBounds>
      </seekAxisAlignedBoxRegion>
    </goalSequence>
  </agent>
)"));
  ASSERT_EQ(scene.actors.size(), 1u);
  const ActorDesc& a = scene.actors[0];
  EXPECT_EQ(a.id, "agent_0");
  EXPECT_EQ(a.start, Vec2(-1, 2));
  ASSERT_EQ(a.waypoints.size(), 2u);
  EXPECT_EQ(a.waypoints[0], Vec2(9, 15));
  EXPECT_EQ(a.waypoints[1], Vec2(-10, 35));
  EXPECT_EQ(a.goal, Vec2(-1, 60));
  ASSERT_TRUE(a.facing.has_value());
  EXPECT_EQ(*a.facing, Vec2(0, -1));
  EXPECT_EQ(a.height, 1.75);
  EXPECT_EQ(a.speed, 1.1);  // the first goal's desiredSpeed
  EXPECT_EQ(a.start_time, 0.0);
  // Arrived within its own radius, and gone from the case, as SteerBench counts it.
  EXPECT_EQ(a.goal_radius, 0.5);
  EXPECT_TRUE(a.leaves_at_goal);
}

TEST(SteerSuiteMapping, SpeedIsClampedIntoTheActorRange) {
  const SceneDesc scene =
      Parsed(Case(Agent(0, 0, 10, 0, 3.7) + Agent(0, 5, 10, 5, 0.1) + Agent(0, 10, 10, 10, 1.3)));
  ASSERT_EQ(scene.actors.size(), 3u);
  EXPECT_EQ(scene.actors[0].speed, 2.5);
  EXPECT_EQ(scene.actors[1].speed, 0.3);
  EXPECT_EQ(scene.actors[2].speed, 1.3);
  EXPECT_EQ(scene.actors[2].id, "agent_2");
}

TEST(SteerSuiteMapping, OptionsSetHeight) {
  SteerSuiteOptions options;
  options.actor_height = 1.6;
  EXPECT_EQ(Parsed(Case(Agent(0, 0, 10, 0)), options).actors[0].height, 1.6);
}

TEST(SteerSuiteMapping, LowBoxIsKeptLow) {
  // more/circle-obstacle-10's 0.25 m box: low enough to step over (0.25 < 0.4 · 0.53 · 1.75).
  const SceneDesc scene = Parsed(Case(R"(
  <obstacle><xmin>-0.9</xmin><xmax>0.9</xmax><ymin>0</ymin><ymax>0.25</ymax><zmin>-0.9</zmin><zmax>0.9</zmax></obstacle>
)" + Agent(-5, 0, 5, 0)));
  EXPECT_EQ(scene.obstacles[0].height, 0.25);
}

TEST(SteerSuiteMapping, RandomRegionOrderIsTolerated) {
  // office-complex.xml writes zmin -40, zmax -50: the interval between them.
  const SceneDesc scene = Parsed(Case(R"(
  <agentRegion>
    <numAgents>5</numAgents>
    <regionBounds><xmin>8</xmin><xmax>20</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-40</zmin><zmax>-50</zmax></regionBounds>
    <initialConditions><direction><x>1</x><y>0</y><z>0</z></direction><radius>0.5</radius><speed>0</speed></initialConditions>
    <goalSequence><seekStaticTarget><targetLocation><x>0</x><y>0</y><z>-60</z></targetLocation><desiredSpeed>1.3</desiredSpeed><timeDuration>1000</timeDuration></seekStaticTarget></goalSequence>
  </agentRegion>
)"));
  ASSERT_EQ(scene.actors.size(), 5u);
  for (const ActorDesc& a : scene.actors) {
    EXPECT_GE(a.start.y(), -50.0);
    EXPECT_LE(a.start.y(), -40.0);
  }
}

TEST(SteerSuiteMapping, LateXmlDeclarationIsTolerated) {
  // concentric-circles.xml and dragon_age/*: a licence comment, then <?xml?> (which XML allows only
  // at the very start). Lines keep their numbers.
  const std::string text = "<!--\n licence\n--><?xml version=\"1.0\" ?>\n" +
                           Case("  <frobnicate/>\n" + Agent(0, 0, 1, 0));
  ExpectOneError(text, ErrorCode::kSchema, Line(LineOf(text, "<frobnicate"), "frobnicate"),
                 {"unknown element <frobnicate>"});
}

// --- Random placement ---------------------------------------------------------------------------

// A fixed wall, an obstacleRegion of 10 squares and an agentRegion of 30 agents with random
// directions and random targets (like EXAMPLE.xml and free-tickets.xml).
const std::string kRegions = Case(R"(
  <obstacle><xmin>-20</xmin><xmax>20</xmax><ymin>0</ymin><ymax>1</ymax><zmin>1.25</zmin><zmax>3</zmax></obstacle>
  <obstacleRegion>
    <numObstacles>10</numObstacles>
    <obstacleSize>2.0</obstacleSize>
    <obstacleHeight>0.2</obstacleHeight>
    <regionBounds><xmin>-20</xmin><xmax>20</xmax><ymin>0</ymin><ymax>1</ymax><zmin>-20</zmin><zmax>20</zmax></regionBounds>
  </obstacleRegion>
  <agentRegion>
    <numAgents>30</numAgents>
    <regionBounds><xmin>-15</xmin><xmax>15</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-15</zmin><zmax>15</zmax></regionBounds>
    <initialConditions><direction><random>true</random></direction><radius>0.5</radius><speed>0</speed></initialConditions>
    <goalSequence>
      <seekStaticTarget><targetLocation><x>0</x><y>0</y><z>0</z></targetLocation><desiredSpeed>1.3</desiredSpeed><timeDuration>1000</timeDuration></seekStaticTarget>
      <seekStaticTarget><targetLocation><random>true</random></targetLocation><desiredSpeed>1.3</desiredSpeed><timeDuration>1000</timeDuration></seekStaticTarget>
    </goalSequence>
  </agentRegion>
)",
                                  "-30 30 -30 30");

TEST(SteerSuiteRegions, PlaceTheCountsGiven) {
  const SceneDesc scene = Parsed(kRegions);
  ASSERT_EQ(scene.obstacles.size(), 11u);  // the wall, then the region's 10 squares
  ASSERT_EQ(scene.actors.size(), 30u);
  EXPECT_EQ(scene.obstacles[0].size, Vec2(40, 1.75));
  for (std::size_t i = 1; i < scene.obstacles.size(); ++i) {
    const ObstacleDesc& square = scene.obstacles[i];
    EXPECT_EQ(square.id, "box_" + std::to_string(i));
    EXPECT_EQ(square.size, Vec2(2, 2));
    EXPECT_EQ(square.height, 0.2);
    EXPECT_EQ(square.yaw_deg, 0.0);
    // Inside the region, the whole square.
    EXPECT_GE(square.center.x() - 1, -20.0);
    EXPECT_LE(square.center.x() + 1, 20.0);
    EXPECT_GE(square.center.y() - 1, -20.0);
    EXPECT_LE(square.center.y() + 1, 20.0);
  }
  EXPECT_EQ(scene.actors.back().id, "agent_29");
}

// Axis-aligned footprints only (every obstacle of kRegions).
double GapToBox(const Vec2& point, const ObstacleDesc& box) {
  const double dx = std::max(std::abs(point.x() - box.center.x()) - 0.5 * box.size.x(), 0.0);
  const double dz = std::max(std::abs(point.y() - box.center.y()) - 0.5 * box.size.y(), 0.0);
  return std::hypot(dx, dz);
}

TEST(SteerSuiteRegions, NothingOverlaps) {
  const SceneDesc scene = Parsed(kRegions);
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    for (std::size_t k = i + 1; k < scene.obstacles.size(); ++k) {
      const ObstacleDesc& a = scene.obstacles[i];
      const ObstacleDesc& b = scene.obstacles[k];
      const bool apart = std::abs(a.center.x() - b.center.x()) >= 0.5 * (a.size.x() + b.size.x()) ||
                         std::abs(a.center.y() - b.center.y()) >= 0.5 * (a.size.y() + b.size.y());
      EXPECT_TRUE(apart) << a.id << " overlaps " << b.id;
    }
  }
  for (std::size_t i = 0; i < scene.actors.size(); ++i) {
    const ActorDesc& a = scene.actors[i];
    EXPECT_GE(a.start.x(), -15.0);
    EXPECT_LE(a.start.x(), 15.0);
    EXPECT_GE(a.start.y(), -15.0);
    EXPECT_LE(a.start.y(), 15.0);
    for (const ObstacleDesc& o : scene.obstacles) {
      EXPECT_GE(GapToBox(a.start, o), 0.5) << a.id << " starts within its radius of " << o.id;
      EXPECT_GE(GapToBox(a.goal, o), 0.5) << a.id << "'s random goal is within 0.5 m of " << o.id;
    }
    for (std::size_t k = i + 1; k < scene.actors.size(); ++k) {
      EXPECT_GE((a.start - scene.actors[k].start).norm(), 1.0)
          << a.id << " overlaps " << scene.actors[k].id;
    }
    ASSERT_TRUE(a.facing.has_value());
    EXPECT_NEAR(a.facing->norm(), 1.0, 1e-12);
    ASSERT_EQ(a.waypoints.size(), 1u);
    EXPECT_EQ(a.waypoints[0], Vec2(0, 0));
    EXPECT_LE(std::abs(a.goal.x()), 30.0);  // a random target: anywhere in the world bounds
    EXPECT_LE(std::abs(a.goal.y()), 30.0);
  }
}

TEST(SteerSuiteRegions, SameInputSameScene) {
  const SceneDesc first = Parsed(kRegions);
  const SceneDesc second = Parsed(kRegions);
  test_support::ExpectSameScene(first, second, 0.0);
  // Byte for byte, as the run writes it.
  EXPECT_EQ(SceneToJson(first), SceneToJson(second));
}

TEST(SteerSuiteRegions, SeedChangesThePlacementOnly) {
  SteerSuiteOptions options;
  options.seed = 7;
  const SceneDesc other = Parsed(kRegions, options);
  const SceneDesc scene = Parsed(kRegions);
  ASSERT_EQ(other.actors.size(), scene.actors.size());
  ASSERT_EQ(other.obstacles.size(), scene.obstacles.size());
  EXPECT_EQ(other.obstacles[0].center, scene.obstacles[0].center);  // the fixed wall
  EXPECT_NE(other.obstacles[1].center, scene.obstacles[1].center);
  EXPECT_NE(other.actors[0].start, scene.actors[0].start);
}

// "[x, z]", each the shortest text that reads back as exactly the double.
std::string Exact(const Vec2& p) {
  std::array<char, 64> buffer;
  std::string out = "[";
  for (int i = 0; i < 2; ++i) {
    const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), p[i]);
    out += std::string(buffer.data(), end) + (i == 0 ? ", " : "]");
  }
  return out;
}

TEST(SteerSuiteRegions, GoldenPlacement) {
  // The first square and agent of kRegions with the default seed, as first computed. SplitMix64
  // and the placement use only + − × ÷ √, so these are the same on every platform; a change here
  // changes every region of every case (document it).
  const SceneDesc scene = Parsed(kRegions);
  EXPECT_EQ(Exact(scene.obstacles[1].center), "[16.082543668141817, -15.579062710889998]");
  EXPECT_EQ(Exact(scene.actors[0].start), "[-13.137997421319863, -7.198524247729834]");
  ASSERT_TRUE(scene.actors[0].facing.has_value());
  EXPECT_EQ(Exact(*scene.actors[0].facing), "[0.9587001559719148, -0.28441872466387697]");
  EXPECT_EQ(Exact(scene.actors[0].goal), "[4.161792950278262, -28.407013532557976]");
}

// --- Errors -------------------------------------------------------------------------------------

TEST(SteerSuiteErrors, MalformedXmlNamesTheLine) {
  const std::string text = Case("  <obstacle>\n    <xmin>1</xmax>\n  </obstacle>\n");
  const std::vector<Error> errors = Errors(text);
  ASSERT_EQ(errors.size(), 1u) << test_support::Describe(errors);
  EXPECT_EQ(errors[0].code, ErrorCode::kSyntax);
  EXPECT_EQ(errors[0].path, "line " + std::to_string(LineOf(text, "<xmin>1</xmax>")));
  EXPECT_NE(errors[0].message.find("malformed XML"), std::string::npos) << errors[0].message;
}

TEST(SteerSuiteErrors, UnclosedElementIsMalformed) {
  const std::vector<Error> errors = Errors("<SteerBenchTestCase>\n  <header>\n");
  ASSERT_EQ(errors.size(), 1u) << test_support::Describe(errors);
  EXPECT_EQ(errors[0].code, ErrorCode::kSyntax);
  EXPECT_EQ(errors[0].path.rfind("line ", 0), 0u) << errors[0].path;
}

TEST(SteerSuiteErrors, EmptyTextIsMalformed) {
  const std::vector<Error> errors = Errors("");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].code, ErrorCode::kSyntax);
}

TEST(SteerSuiteErrors, WrongRootIsNamed) {
  ExpectOneError("<scene>\n</scene>\n", ErrorCode::kSchema, Line(1, "scene"),
                 {"expected the root element <SteerBenchTestCase>"});
}

TEST(SteerSuiteErrors, UnknownElementIsNamedWithItsLine) {
  const std::string text = Case(Agent(0, 0, 10, 0) + "  <teleporter><x>1</x></teleporter>\n");
  ExpectOneError(text, ErrorCode::kSchema, Line(LineOf(text, "<teleporter>"), "teleporter"),
                 {"unknown element <teleporter> in <SteerBenchTestCase>", "expected one of"});
}

TEST(SteerSuiteErrors, UnknownChildIsNamedWithItsLine) {
  const std::string text = Case(R"(
  <obstacle><xmin>0</xmin><xmax>1</xmax><ymin>0</ymin><ymax>1</ymax><zmin>0</zmin><zmax>1</zmax>
    <colour>grey</colour>
  </obstacle>
)" + Agent(-5, 0, 5, 5));
  ExpectOneError(text, ErrorCode::kSchema, Line(LineOf(text, "<colour>"), "colour"),
                 {"unknown element <colour> in <obstacle>", "xmin, xmax, ymin, ymax, zmin, zmax"});
}

TEST(SteerSuiteErrors, UnsupportedGoalTypeIsNamedWithItsLine) {
  const std::string text = Case(R"(
  <agent>
    <initialConditions>
      <radius>0.5</radius>
      <position> <x>0</x> <y>0</y> <z>0</z> </position>
      <direction> <x>1</x> <y>0</y> <z>0</z> </direction>
      <speed>0</speed>
    </initialConditions>
    <goalSequence>
      <seekStaticTarget>
        <targetLocation> <x>10</x> <y>0</y> <z>0</z> </targetLocation>
        <desiredSpeed>1.3</desiredSpeed>
        <timeDuration>1000.0</timeDuration>
      </seekStaticTarget>
      <seekDynamicTarget>
        <targetName>B</targetName> <random>false</random>
        <desiredSpeed>1.3</desiredSpeed> <timeDuration>1000.0</timeDuration>
      </seekDynamicTarget>
    </goalSequence>
  </agent>
)");
  ExpectOneError(text, ErrorCode::kUnsupported,
                 Line(LineOf(text, "<seekDynamicTarget>"), "seekDynamicTarget"),
                 {"goal type <seekDynamicTarget> is not supported", "seekStaticTarget"});
}

TEST(SteerSuiteErrors, EveryUnsupportedGoalIsReported) {
  const std::string goals[] = {"fleeStaticTarget",    "fleeDynamicTarget",    "idle",
                               "flowStaticDirection", "flowDynamicDirection", "seekDynamicTarget"};
  for (const std::string& goal : goals) {
    std::string text = Case(Agent(0, 0, 10, 0));
    const std::string marker = "</seekStaticTarget>\n";
    text.insert(text.find(marker) + marker.size(), "      <" + goal + "/>\n");
    ExpectOneError(text, ErrorCode::kUnsupported, Line(LineOf(text, "<" + goal + "/>"), goal),
                   {"goal type <" + goal + "> is not supported"});
  }
}

TEST(SteerSuiteErrors, UnknownGoalTypeIsASchemaError) {
  std::string text = Case(Agent(0, 0, 10, 0));
  text.replace(text.find("<seekStaticTarget>"), 18, "<seekStaticTargets>");
  text.replace(text.find("</seekStaticTarget>"), 19, "</seekStaticTargets>");
  ExpectOneError(text, ErrorCode::kSchema,
                 Line(LineOf(text, "<seekStaticTargets>"), "seekStaticTargets"),
                 {"unknown goal type <seekStaticTargets>"});
}

TEST(SteerSuiteErrors, EmitterIsUnsupported) {
  const std::string text = Case("  <agentEmitter><name>E</name></agentEmitter>\n");
  ExpectOneError(text, ErrorCode::kUnsupported,
                 Line(LineOf(text, "<agentEmitter>"), "agentEmitter"),
                 {"<agentEmitter> is not supported"});
}

TEST(SteerSuiteErrors, MissingChildIsNamedAtItsParent) {
  const std::string text = Case(R"(
  <obstacle><xmin>0</xmin><xmax>1</xmax><ymin>0</ymin><zmin>0</zmin><zmax>1</zmax></obstacle>
)" + Agent(-5, 0, 5, 5));
  ExpectOneError(text, ErrorCode::kSchema, Line(LineOf(text, "<obstacle>"), "obstacle"),
                 {"missing <ymax>"});
}

TEST(SteerSuiteErrors, BadNumberIsQuoted) {
  const std::string text = Case(R"(
  <obstacle><xmin>0</xmin><xmax>1,5</xmax><ymin>0</ymin><ymax>1</ymax><zmin>0</zmin><zmax>1</zmax></obstacle>
)" + Agent(-5, 0, 5, 5));
  ExpectOneError(text, ErrorCode::kInvalidValue, Line(LineOf(text, "<xmax>1,5"), "xmax"),
                 {"expected a number", "\"1,5\""});
}

TEST(SteerSuiteErrors, GoalSequenceMustHaveAGoal) {
  std::string text = Case(Agent(0, 0, 10, 0));
  const std::size_t begin = text.find("      <seekStaticTarget>");
  const std::size_t end = text.find("</seekStaticTarget>\n") + 20;
  text.erase(begin, end - begin);
  ExpectOneError(text, ErrorCode::kSchema, Line(LineOf(text, "<goalSequence>"), "goalSequence"),
                 {"at least one goal"});
}

TEST(SteerSuiteErrors, ObstacleWithNoHeightIsUnsupported) {
  // forest.xml's border walls: 0 m tall.
  const std::string text = Case(R"(
  <obstacle><xmin>-100</xmin><xmax>-99</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-100</zmin><zmax>100</zmax></obstacle>
)" + Agent(0, 0, 10, 0));
  ExpectOneError(text, ErrorCode::kUnsupported, Line(LineOf(text, "<obstacle>"), "obstacle"),
                 {"no height (ymax 0)"});
}

TEST(SteerSuiteErrors, RandomTargetNeedsUsableWorldBounds) {
  // circle-20.xml's world bounds run from -100 to -200: fine until something random needs them.
  std::string text = Case(Agent(0, 0, 10, 0), "-100 -200 -100 -200");
  EXPECT_EQ(Parsed(text).actors.size(), 1u);
  text.replace(text.find("<x>10</x> <y>0</y> <z>0</z>"), 27, "<random>true</random>");
  ExpectOneError(text, ErrorCode::kInvalidValue, Line(LineOf(text, "<agent>"), "agent"),
                 {"random position needs <worldBounds>"});
}

TEST(SteerSuiteErrors, StartInsideObstacleIsReportedAtTheAgent) {
  const std::string text = Case(R"(
  <obstacle><xmin>-1</xmin><xmax>1</xmax><ymin>0</ymin><ymax>1</ymax><zmin>-1</zmin><zmax>1</zmax></obstacle>
)" + Agent(-5, 0, 5, 0) + Agent(0.5, 0.5, 5, 5));
  const int line = LineOf(text, "<x>0.5</x>") - 4;  // the second <agent>
  ExpectOneError(text, ErrorCode::kInvalidScene, Line(line, "agent"),
                 {"agent_1: start [0.5, 0.5] is inside obstacle \"box_0\""});
}

TEST(SteerSuiteErrors, ReportsEveryProblemAtOnce) {
  const std::string text = Case(R"(
  <obstacle><xmin>0</xmin><xmax>1</xmax><ymin>0</ymin><ymax>1</ymax><zmin>0</zmin></obstacle>
  <wormhole/>
)" + Agent(0, 0, 10, 0) + "  <agentEmitter/>\n");
  EXPECT_EQ(Errors(text).size(), 3u) << test_support::Describe(Errors(text));
}

TEST(SteerSuiteFiles, MissingFileIsAnIoError) {
  const Result<SceneDesc> scene = LoadSteerSuiteFile("/nonexistent/case.xml");
  ASSERT_FALSE(scene.ok());
  ASSERT_EQ(scene.errors().size(), 1u);
  EXPECT_EQ(scene.errors()[0].code, ErrorCode::kIo);
  EXPECT_EQ(scene.errors()[0].file, "/nonexistent/case.xml");
  EXPECT_NE(scene.errors()[0].message.find("No such file"), std::string::npos);
}

TEST(SteerSuiteFiles, RecognisesTheExtension) {
  EXPECT_TRUE(IsSteerSuitePath("case.xml"));
  EXPECT_TRUE(IsSteerSuitePath("dir/CASE.XML"));
  EXPECT_FALSE(IsSteerSuitePath("scene.json"));
  EXPECT_FALSE(IsSteerSuitePath("xml"));
  EXPECT_FALSE(IsSteerSuitePath(".xml"));
  EXPECT_FALSE(IsSteerSuitePath("case.xml.json"));
}

// --- Our low-obstacle variants (scenes/steersuite) -----------------------------------------------

// The step-over affordance for the default 1.75 m actor: height < 0.4 leg length, leg 0.53 H.
constexpr double kStepOverLimit = 0.4 * 0.53 * 1.75;  // [m]

TEST(SteerSuiteFiles, LowVariantsHaveObstaclesToStepOver) {
  for (const char* name : {"simple-obstacle-2-low.xml", "curves-low.xml"}) {
    SCOPED_TRACE(name);
    const Result<SceneDesc> scene =
        LoadSteerSuiteFile(std::string(TAUWALK_SOURCE_DIR) + "/scenes/steersuite/" + name);
    ASSERT_TRUE(scene.ok()) << test_support::Describe(scene.errors());
    const auto low =
        std::count_if(scene->obstacles.begin(), scene->obstacles.end(), [](const ObstacleDesc& o) {
          const double depth = std::min(o.size.x(), o.size.y());
          return o.height < kStepOverLimit && depth < 0.25;
        });
    EXPECT_GE(low, 2);
    EXPECT_EQ(scene->actors.size(), 1u);
  }
}

// --- Every public case --------------------------------------------------------------------------

fs::path SharedCases() { return test_support::SteerSuiteDir(); }

// INDEX.txt: "file | agents | obstacles(...) | ...", the counts SteerSuite's cases declare.
std::map<std::string, std::pair<std::size_t, std::size_t>> ReadIndex() {
  std::map<std::string, std::pair<std::size_t, std::size_t>> index;
  std::ifstream in(SharedCases() / "INDEX.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, '|');) cells.push_back(cell);
    if (cells.size() < 3) continue;
    const auto trim = [](std::string s) {
      s.erase(0, s.find_first_not_of(' '));
      s.erase(s.find_last_not_of(' ') + 1);
      return s;
    };
    index[trim(cells[0])] = {std::stoul(trim(cells[1])), std::stoul(trim(cells[2]))};
  }
  return index;
}

// The cases that do not load, and the one element (with its error code) that stops each.
struct Refusal {
  ErrorCode code;
  std::string element;  // in every error's path
};
const std::map<std::string, Refusal> kRefused = {
    // Dynamic targets and idling: tauwalk actors walk to fixed points.
    {"EXAMPLE.xml", {ErrorCode::kUnsupported, ""}},  // lines: ExampleNamesEachUnsupportedGoal
    // Emitters add agents during the run.
    {"simple-emitter.xml", {ErrorCode::kUnsupported, "<agentEmitter>"}},
    {"simple-emitter2.xml", {ErrorCode::kUnsupported, "<agentEmitter>"}},
    // Border walls 0 m tall (500, 5000 and 50 agents).
    {"forest.xml", {ErrorCode::kUnsupported, "<obstacle>"}},
    {"scenarioSpace.xml", {ErrorCode::kUnsupported, "<obstacle>"}},
    {"urban.xml", {ErrorCode::kUnsupported, "<obstacle>"}},
};

TEST(SteerSuiteSharedCases, EachLoadsOrIsRefusedByName) {
  if (!fs::is_directory(SharedCases())) GTEST_SKIP() << test_support::NoSteerSuiteCases();
  const auto index = ReadIndex();
  std::size_t loaded = 0, refused = 0;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(SharedCases())) {
    if (entry.path().extension() != ".xml") continue;
    const std::string name = fs::relative(entry.path(), SharedCases()).generic_string();
    SCOPED_TRACE(name);
    const Result<SceneDesc> scene = LoadSteerSuiteFile(entry.path().string());
    const auto refusal = kRefused.find(name);
    if (refusal == kRefused.end()) {
      ASSERT_TRUE(scene.ok()) << test_support::Describe(scene.errors());
      EXPECT_TRUE(ValidateScene(scene.value(), name).ok());
      ++loaded;
      // The counts agree with the index, written independently of this reader.
      const auto row = index.find(name);
      ASSERT_NE(row, index.end()) << "not in INDEX.txt";
      EXPECT_EQ(scene->actors.size(), row->second.first);
      EXPECT_EQ(scene->obstacles.size(), row->second.second);
      continue;
    }
    ++refused;
    ASSERT_FALSE(scene.ok()) << "loads now: take it off the refused list";
    for (const Error& error : scene.errors()) {
      EXPECT_EQ(error.code, refusal->second.code) << error.ToString();
      EXPECT_EQ(error.path.rfind("line ", 0), 0u) << error.ToString();
      EXPECT_NE(error.path.find(refusal->second.element), std::string::npos) << error.ToString();
      EXPECT_TRUE(error.message.find("not supported") != std::string::npos ||
                  error.message.find("no height") != std::string::npos)
          << error.ToString();
    }
  }
  EXPECT_EQ(refused, kRefused.size());
  EXPECT_GE(loaded, 90u);
}

TEST(SteerSuiteSharedCases, ExampleNamesEachUnsupportedGoal) {
  const fs::path file = SharedCases() / "EXAMPLE.xml";
  if (!fs::exists(file)) GTEST_SKIP() << test_support::NoSteerSuiteCases();
  const Result<SceneDesc> scene = LoadSteerSuiteFile(file.string());
  ASSERT_FALSE(scene.ok());
  std::vector<std::string> places;
  for (const Error& error : scene.errors()) places.push_back(error.path);
  EXPECT_EQ(places, (std::vector<std::string>{"line 142: <fleeDynamicTarget>",
                                              "line 161: <seekDynamicTarget>", "line 195: <idle>"}))
      << test_support::Describe(scene.errors());
}

TEST(SteerSuiteSharedCases, SmallCasesAllLoadButTheEmitters) {
  // The cases of up to 20 agents (what one scene of walkers is for): all load, but the two whose
  // agents come from an <agentEmitter>.
  if (!fs::is_directory(SharedCases())) GTEST_SKIP() << test_support::NoSteerSuiteCases();
  std::size_t small = 0;
  std::set<std::string> failed;
  for (const auto& [name, counts] : ReadIndex()) {
    if (counts.first > 20) continue;
    ++small;
    if (!LoadSteerSuiteFile((SharedCases() / name).string()).ok()) failed.insert(name);
  }
  EXPECT_EQ(failed, (std::set<std::string>{"simple-emitter.xml", "simple-emitter2.xml"}));
  EXPECT_GE(small, 60u);
}

TEST(SteerSuiteSharedCases, DragonAgeMapKeepsItsBoxes) {
  const fs::path file = SharedCases() / "dragon_age" / "brc100d-1Agent.xml";
  if (!fs::exists(file)) GTEST_SKIP() << test_support::NoSteerSuiteCases();
  const Result<SceneDesc> scene = LoadSteerSuiteFile(file.string());
  ASSERT_TRUE(scene.ok()) << test_support::Describe(scene.errors());
  ASSERT_EQ(scene->obstacles.size(), 1948u);
  // Its first box: x -256..255.99, z -245.99..-245.01, 1 m tall.
  const ObstacleDesc& first = scene->obstacles[0];
  EXPECT_NEAR(first.center.x(), -0.005, kExact);
  EXPECT_NEAR(first.center.y(), -245.5, kExact);
  EXPECT_NEAR(first.size.x(), 511.99, kExact);
  EXPECT_NEAR(first.size.y(), 0.98, 1e-9);
  EXPECT_EQ(first.height, 1.0);
  EXPECT_EQ(scene->obstacles.back().id, "box_1947");
}

}  // namespace
}  // namespace tauwalk::scene
