#include "tauwalk/io/bvh.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <locale>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/external_data.h"
#include "tauwalk/animation/clip.h"
#include "tauwalk/animation/skeleton.h"
#include "tauwalk/body/body.h"

namespace tauwalk::io {
namespace {

namespace fs = std::filesystem;
using animation::Clip;
using animation::Pose;
using animation::Quat;
using animation::Skeleton;

// Per joint after a write and read back: positions keep 7 decimals and angles 6.
constexpr double kRoundTrip = 1e-6;  // [m]
constexpr double kTight = 1e-9;

Skeleton MakeTestSkeleton() { return animation::MakeSkeleton(body::MakeBody(1.75, 1.35).value()); }

Quat About(const Vec3& axis, double deg) {
  return Quat(Eigen::AngleAxisd(DegToRad(deg), axis.normalized()));
}

// Uniform over rotations: a normalised 4-D Gaussian sample.
Quat RandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Quat q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized();
}

Clip RandomClip(const Skeleton& skeleton, int frames, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0);
  Clip clip;
  clip.fps = 60.0;
  for (int f = 0; f < frames; ++f) {
    Pose pose;
    pose.root_position = {coordinate(rng), 1.0 + 0.1 * coordinate(rng), coordinate(rng)};
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
      pose.rotations.push_back(RandomRotation(rng));
    }
    clip.frames.push_back(pose);
  }
  // Rotations at and next to gimbal lock of the Z-X-Y order (X = +-90 degrees), and the identity.
  const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
  for (const Quat& q : {About(z, 30) * About(x, 90) * About(y, 10), About(x, -90),
                        About(z, -40) * About(x, 89.9999) * About(y, 170), Quat::Identity(),
                        About(z, -10), About(Vec3(1, 1, 1), 179.99)}) {
    Pose pose = clip.frames.back();
    pose.rotations.assign(skeleton.joints.size(), q);
    clip.frames.push_back(pose);
  }
  return clip;
}

std::vector<Vec3> Fk(const Skeleton& skeleton, const Pose& pose) {
  std::vector<Vec3> out;
  animation::ForwardKinematics(skeleton, pose, out);
  return out;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

// The messages of a failed parse, joined.
std::string ParseErrors(const std::string& text) {
  const Result<BvhAnimation> result = ParseBvh(text);
  if (result.ok()) return "";
  std::string out;
  for (const Error& e : result.errors()) out += e.ToString() + "\n";
  return out;
}

TEST(BvhTest, RoundTripReproducesSkeletonAndJointPositions) {
  const Skeleton skeleton = MakeTestSkeleton();
  const Clip clip = RandomClip(skeleton, 40, 20261214);
  const std::string text = BvhToText(skeleton, clip);
  const Result<BvhAnimation> parsed = ParseBvh(text);
  ASSERT_TRUE(parsed.ok()) << parsed.errors()[0].ToString();
  const Skeleton& back = parsed->skeleton;
  ASSERT_EQ(back.joints.size(), skeleton.joints.size());
  for (std::size_t i = 0; i < skeleton.joints.size(); ++i) {
    const animation::Joint& a = skeleton.joints[i];
    const animation::Joint& b = back.joints[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.parent, b.parent) << a.name;
    EXPECT_LT((a.offset - b.offset).norm(), kRoundTrip) << a.name;
    EXPECT_EQ(a.has_end_site, b.has_end_site) << a.name;
    EXPECT_LT((a.end_site - b.end_site).norm(), kRoundTrip) << a.name;
  }
  EXPECT_EQ(parsed->clip.fps, 60.0);  // 0.01666667 is how 60 fps is written: read back exactly
  ASSERT_EQ(parsed->clip.frames.size(), clip.frames.size());
  double worst = 0.0;
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    const std::vector<Vec3> expected = Fk(skeleton, clip.frames[f]);
    const std::vector<Vec3> actual = Fk(back, parsed->clip.frames[f]);
    ASSERT_EQ(expected.size(), actual.size());
    for (std::size_t j = 0; j < expected.size(); ++j) {
      const double error = (expected[j] - actual[j]).norm();
      worst = std::max(worst, error);
      EXPECT_LT(error, kRoundTrip) << "frame " << f << " point " << j;
    }
  }
  // 7 decimals on lengths, 6 on angles: the error is ~1e-7 m, well inside the tolerance.
  EXPECT_LT(worst, 0.25 * kRoundTrip);
}

TEST(BvhTest, WritesChannelsInTheStatedOrder) {
  // R = Rz(30) Rx(20) Ry(10) must come out as the three numbers 30 20 10, in the channel order
  // Zrotation Xrotation Yrotation: how BVH readers (and bvhcheck.py's fk) compose them.
  const Skeleton skeleton = MakeTestSkeleton();
  Clip clip;
  Pose pose;
  pose.root_position = {1.5, 0.9, -2.25};
  pose.rotations.assign(skeleton.joints.size(), Quat::Identity());
  pose.rotations[0] =
      About(Vec3::UnitZ(), 30) * About(Vec3::UnitX(), 20) * About(Vec3::UnitY(), 10);
  pose.rotations[1] = About(Vec3::UnitZ(), -10);  // not "170 180 180"
  clip.frames.push_back(pose);
  const std::vector<std::string> lines = Lines(BvhToText(skeleton, clip));
  ASSERT_FALSE(lines.empty());
  std::istringstream motion(lines.back());
  std::vector<double> values;
  for (double v; motion >> v;) values.push_back(v);
  ASSERT_EQ(values.size(), 6 + 3 * (skeleton.joints.size() - 1));
  const std::vector<double> expected = {1.5, 0.9, -2.25, 30, 20, 10, -10, 0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(values[i], expected[i], 1e-6) << i;
}

TEST(BvhTest, EulerAnglesStayContinuousAcrossFrames) {
  // A root spinning twice round: each frame's yaw is within one step of the last (no 360 jumps
  // that would make an animation curve spin the other way).
  const Skeleton skeleton = MakeTestSkeleton();
  Clip clip;
  for (int f = 0; f <= 144; ++f) {
    Pose pose;
    pose.root_position = skeleton.joints[0].offset;
    pose.rotations.assign(skeleton.joints.size(), Quat::Identity());
    pose.rotations[0] = About(Vec3::UnitY(), 5.0 * f) * About(Vec3::UnitX(), 10.0);
    clip.frames.push_back(pose);
  }
  const std::vector<std::string> lines = Lines(BvhToText(skeleton, clip));
  std::vector<std::vector<double>> rows;
  for (std::size_t i = lines.size() - clip.frames.size(); i < lines.size(); ++i) {
    std::istringstream in(lines[i]);
    std::vector<double> v;
    for (double x; in >> x;) v.push_back(x);
    rows.push_back(v);
  }
  for (std::size_t f = 1; f < rows.size(); ++f) {
    for (int c = 3; c < 6; ++c) {
      EXPECT_LT(std::abs(rows[f][c] - rows[f - 1][c]), 10.0) << f << " " << c;
    }
  }
  EXPECT_NEAR(rows.back()[5] - rows.front()[5], 720.0, 1e-6);  // Yrotation went twice round
}

TEST(BvhTest, FileIsLineBased) {
  const Skeleton skeleton = MakeTestSkeleton();
  const Clip clip = RandomClip(skeleton, 10, 7);
  const std::string text = BvhToText(skeleton, clip);
  const std::vector<std::string> lines = Lines(text);
  ASSERT_GE(lines.size(), 3u);
  EXPECT_EQ(lines[0], "HIERARCHY");
  EXPECT_EQ(text.back(), '\n');
  std::size_t motion = 0;
  int roots = 0, joints = 0, end_sites = 0, open = 0;
  std::string previous;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string t = Trim(lines[i]);
    if (t == "MOTION") {
      motion = i;
      break;
    }
    // Braces alone on their lines.
    if (t.find_first_of("{}") != std::string::npos) {
      EXPECT_TRUE(t == "{" || t == "}") << "line " << i + 1 << ": " << t;
    }
    if (t == "{") ++open;
    if (t == "}") --open;
    if (t.rfind("ROOT ", 0) == 0) ++roots;
    if (t.rfind("JOINT ", 0) == 0) ++joints;
    if (t == "End Site") ++end_sites;
    // Six channels on the root, three rotations on every other joint.
    if (t.rfind("CHANNELS", 0) == 0) {
      EXPECT_EQ(t, previous.rfind("ROOT", 0) == 0
                       ? "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"
                       : "CHANNELS 3 Zrotation Xrotation Yrotation");
    }
    if (t.rfind("ROOT ", 0) == 0 || t.rfind("JOINT ", 0) == 0) previous = t;
  }
  ASSERT_GT(motion, 0u);
  EXPECT_EQ(open, 0);
  EXPECT_EQ(roots, 1);
  EXPECT_EQ(joints + roots, static_cast<int>(skeleton.joints.size()));
  EXPECT_EQ(end_sites, 5);  // head, hands, toes: every leaf
  ASSERT_GT(lines.size(), motion + 2);
  // Frames: N equals the number of motion lines.
  const std::string frames_line = lines[motion + 1];
  ASSERT_EQ(frames_line.rfind("Frames: ", 0), 0u) << frames_line;
  EXPECT_EQ(std::stoul(frames_line.substr(8)), lines.size() - motion - 3);
  EXPECT_EQ(std::stoul(frames_line.substr(8)), clip.frames.size());
  // Frame Time with at least 8 decimals.
  const std::string time_line = lines[motion + 2];
  ASSERT_EQ(time_line.rfind("Frame Time: ", 0), 0u) << time_line;
  const std::string time = time_line.substr(12);
  ASSERT_NE(time.find('.'), std::string::npos);
  EXPECT_GE(time.size() - time.find('.') - 1, 8u) << time;
  EXPECT_EQ(time, "0.01666667");
  // Motion lines: plain decimals (no exponent, no comma), one per channel.
  for (std::size_t i = motion + 3; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i].find_first_of("eE,"), std::string::npos) << lines[i];
    EXPECT_NE(lines[i].front(), ' ');
    std::istringstream in(lines[i]);
    std::size_t count = 0;
    for (std::string word; in >> word;) ++count;
    EXPECT_EQ(count, 6 + 3 * (skeleton.joints.size() - 1));
  }
}

TEST(BvhTest, NumbersIgnoreTheLocale) {
  const char* previous = std::setlocale(LC_ALL, nullptr);
  const std::string saved = previous ? previous : "C";
  bool switched = false;
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8"}) {
    if (std::setlocale(LC_ALL, name) != nullptr) {
      switched = true;
      break;
    }
  }
  if (!switched) GTEST_SKIP() << "no locale with a decimal comma installed";
  const Skeleton skeleton = MakeTestSkeleton();
  const std::string text = BvhToText(skeleton, RandomClip(skeleton, 3, 1));
  const bool parsed = ParseBvh(text).ok();
  std::setlocale(LC_ALL, saved.c_str());
  EXPECT_EQ(text.find(','), std::string::npos);
  EXPECT_TRUE(parsed);
}

// A C++ locale that writes 1234.5 as "1.234,5", installed globally: streams created afterwards use
// it, so a writer built on ostringstream would leak commas into the file.
struct CommaDecimals : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

TEST(BvhTest, NumbersIgnoreTheGlobalStreamLocale) {
  const std::locale saved =
      std::locale::global(std::locale(std::locale::classic(), new CommaDecimals));
  std::ostringstream probe;
  probe << 1234.5;
  const Skeleton skeleton = MakeTestSkeleton();
  const std::string text = BvhToText(skeleton, RandomClip(skeleton, 3, 1));
  const bool parsed = ParseBvh(text).ok();
  std::locale::global(saved);
  EXPECT_EQ(probe.str(), "1.234,5");  // the locale really is in force
  EXPECT_EQ(text.find(','), std::string::npos);
  EXPECT_TRUE(parsed);
}

TEST(BvhTest, WritesAnyParentsFirstOrderDepthFirst) {
  // Breadth-first: root, its two children, then their children. The file lists joints depth first,
  // and the motion columns follow the file's order.
  Skeleton s;
  auto add = [&](const char* name, int parent, const Vec3& offset, bool end_site) {
    animation::Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    j.has_end_site = end_site;
    j.end_site = end_site ? Vec3(0, 0, 0.1) : Vec3::Zero();
    s.joints.push_back(j);
  };
  add("Root", -1, {0, 1, 0}, false);
  add("A", 0, {0.2, 0, 0}, false);
  add("B", 0, {-0.2, 0, 0}, false);
  add("A1", 1, {0, -0.5, 0}, true);
  add("B1", 2, {0, -0.5, 0}, true);
  Clip clip;
  std::mt19937 rng(3);
  Pose pose;
  pose.root_position = {0.1, 1.0, 0.2};
  for (std::size_t j = 0; j < s.joints.size(); ++j) pose.rotations.push_back(RandomRotation(rng));
  clip.frames.push_back(pose);
  const Result<BvhAnimation> r = ParseBvh(BvhToText(s, clip));
  ASSERT_TRUE(r.ok()) << r.errors()[0].ToString();
  std::vector<std::string> names;
  for (const animation::Joint& j : r->skeleton.joints) names.push_back(j.name);
  EXPECT_EQ(names, (std::vector<std::string>{"Root", "A", "A1", "B", "B1"}));
  const std::vector<Vec3> ours = Fk(s, pose);
  const std::vector<Vec3> back = Fk(r->skeleton, r->clip.frames[0]);
  for (std::size_t i = 0; i < s.joints.size(); ++i) {
    const int k = r->skeleton.Find(s.joints[i].name);
    ASSERT_GE(k, 0);
    EXPECT_LT((ours[i] - back[k]).norm(), kRoundTrip) << s.joints[i].name;
  }
  // End sites: A1's then B1's in both (joint order), so they compare directly.
  EXPECT_LT((ours[5] - back[5]).norm(), kRoundTrip);
  EXPECT_LT((ours[6] - back[6]).norm(), kRoundTrip);
}

TEST(BvhTest, SameInputSameBytes) {
  const Skeleton skeleton = MakeTestSkeleton();
  EXPECT_EQ(BvhToText(skeleton, RandomClip(skeleton, 5, 11)),
            BvhToText(skeleton, RandomClip(skeleton, 5, 11)));
}

TEST(BvhTest, ZeroFramesAndOddFrameRates) {
  const Skeleton skeleton = MakeTestSkeleton();
  Clip clip;
  clip.fps = 1.0 / 0.0123;
  const Result<BvhAnimation> empty = ParseBvh(BvhToText(skeleton, clip));
  ASSERT_TRUE(empty.ok()) << empty.errors()[0].ToString();
  EXPECT_TRUE(empty->clip.frames.empty());
  EXPECT_NEAR(empty->clip.fps, clip.fps, 1e-6 * clip.fps);
  clip.fps = 30.0;
  EXPECT_EQ(ParseBvh(BvhToText(skeleton, clip))->clip.fps, 30.0);
}

// A small valid file, edited by the error tests.
constexpr const char* kSmall =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "\tOFFSET 0 1 0\n"
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "\tJOINT Spine\n"
    "\t{\n"
    "\t\tOFFSET 0 0.1 0\n"
    "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
    "\t\tEnd Site\n"
    "\t\t{\n"
    "\t\t\tOFFSET 0 0.5 0\n"
    "\t\t}\n"
    "\t}\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.03333333\n"
    "0 1 0 0 0 0 0 0 0\n"
    "0.5 1 0 90 0 0 0 45 0\n";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(BvhTest, ReadsAHandWrittenFile) {
  const Result<BvhAnimation> r = ParseBvh(kSmall);
  ASSERT_TRUE(r.ok()) << r.errors()[0].ToString();
  ASSERT_EQ(r->skeleton.joints.size(), 2u);
  EXPECT_EQ(r->skeleton.joints[1].name, "Spine");
  EXPECT_EQ(r->clip.fps, 30.0);
  ASSERT_EQ(r->clip.frames.size(), 2u);
  const std::vector<Vec3> p = Fk(r->skeleton, r->clip.frames[1]);
  // Root at (0.5, 1, 0) turned 90 degrees about Z: the spine's +Y offset points to -X.
  EXPECT_TRUE(p[0].isApprox(Vec3(0.5, 1.0, 0.0), kTight));
  EXPECT_TRUE(p[1].isApprox(Vec3(0.4, 1.0, 0.0), kTight));
  // The spine's own 45 degrees about X do not move it, only its end site.
  EXPECT_NEAR(p[2].z(), 0.5 * std::sin(DegToRad(45.0)), kTight);
}

TEST(BvhTest, ErrorsNameTheLine) {
  struct Case {
    std::string text;
    std::string expected;  // substring of the error
  };
  const std::vector<Case> cases = {
      {"", "line 1: expected HIERARCHY"},
      {Replace(kSmall, "ROOT Hips\n{", "ROOT Hips {"), "line 2"},
      {Replace(kSmall, "\t\t}\n\t}\n}", "\t\t}\n\t}"),
       "line 15: expected JOINT, End Site or '}', got 'MOTION'"},
      {Replace(kSmall, "OFFSET 0 0.1 0", "OFFSET 0 0,1 0"),
       "line 8: expected a finite number, got '0,1'"},
      {Replace(kSmall, "OFFSET 0 0.1 0", "OFFSET 0 nan 0"), "line 8"},
      {Replace(kSmall, "CHANNELS 3 Zrotation", "CHANNELS 3 Wrotation"), "line 9: unknown channel"},
      {Replace(kSmall, "CHANNELS 3 Zrotation Xrotation", "CHANNELS 3 Xrotation Xrotation"),
       "line 9"},
      {Replace(kSmall, "CHANNELS 3 Zrotation Xrotation Yrotation",
               "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"),
       "line 9"},
      {Replace(kSmall, "CHANNELS 3 Zrotation", "CHANNELS 4 Zrotation"), "line 9"},
      {Replace(kSmall, "\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 0.5 0\n\t\t}\n", ""),
       "line 10: expected an End Site"},
      {Replace(kSmall, "Frames: 2", "Frames: 3"), "only 2 motion lines"},
      {Replace(kSmall, "Frames: 2", "Frames: 1"), "line 20: more motion lines"},
      {Replace(kSmall, "Frames: 2", "Frames: 999999999999"), "only 2 motion lines"},
      {Replace(kSmall, "Frames: 2", "Frames: -2"), "line 17"},
      {Replace(kSmall, "Frame Time: 0.03333333", "Frame Time: 0"), "line 18"},
      {Replace(kSmall, "0.5 1 0 90 0 0 0 45 0", "0.5 1 0 90 0 0 0 45"),
       "line 20: expected 9 numbers"},
      {Replace(kSmall, "0.5 1 0 90", "0.5 1 0 9O"), "line 20: expected a finite number, got '9O'"},
      {Replace(kSmall, "0.5 1 0 90", "0.5 1 0 1e999"), "line 20"},
      {Replace(kSmall, "}\nMOTION", "}\nROOT Other\nMOTION"), "line 16: expected MOTION"},
  };
  for (const Case& c : cases) {
    const std::string errors = ParseErrors(c.text);
    EXPECT_NE(errors.find(c.expected), std::string::npos)
        << "expected '" << c.expected << "' in: " << errors << "\nfor:\n"
        << c.text;
  }
}

TEST(BvhTest, ChannelLayoutsWeDoNotReadAreUnsupported) {
  const std::string text =
      Replace(kSmall, "CHANNELS 3 Zrotation Xrotation Yrotation",
              "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation");
  const Result<BvhAnimation> r = ParseBvh(text);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors()[0].code, ErrorCode::kUnsupported);
}

TEST(BvhTest, ReadsOtherRotationOrders) {
  // Y-X-Z channels on the spine, 90 90 0: R = Ry(90) Rx(90), which takes its end site (0, 0.5, 0)
  // to (0.5, 0, 0).
  const std::string text = Replace(Replace(kSmall, "CHANNELS 3 Zrotation Xrotation Yrotation",
                                           "CHANNELS 3 Yrotation Xrotation Zrotation"),
                                   "0.5 1 0 90 0 0 0 45 0", "0 1 0 0 0 0 90 90 0");
  const Result<BvhAnimation> r = ParseBvh(text);
  ASSERT_TRUE(r.ok()) << r.errors()[0].ToString();
  const std::vector<Vec3> p = Fk(r->skeleton, r->clip.frames[1]);
  const Vec3 expected = About(Vec3::UnitY(), 90) * About(Vec3::UnitX(), 90) * Vec3(0, 0.5, 0);
  EXPECT_TRUE((p[2] - p[1]).isApprox(expected, kTight));
  EXPECT_TRUE(expected.isApprox(Vec3(0.5, 0, 0), kTight));
}

// ------------------------------------------------------------------ bvhcheck.py, the reference

class BvhCheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    tool_ = test_support::ReferenceChecker("bvhcheck.py");
    if (!fs::exists(tool_)) GTEST_SKIP() << test_support::NoReferenceChecker(tool_);
    if (std::system("python3 --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
    dir_ = fs::temp_directory_path() / ("tauwalk_bvh_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    if (!dir_.empty()) fs::remove_all(dir_, ignored);
  }

  fs::path Write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // Runs a command; its stdout and exit code.
  static std::string Run(const std::string& command, int& exit_code) {
    std::string out;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) {
      exit_code = -1;
      return out;
    }
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) {
      out.append(buffer, n);
    }
    const int status = ::pclose(pipe);
    exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
  }

  static std::string Quote(const fs::path& p) { return "'" + p.string() + "'"; }

  // An empty street, one actor walking to (goal_x, goal_z).
  fs::path WriteScene(double goal_x, double goal_z) const {
    nlohmann::json scene = {{"format", "tauwalk.scene/1"},
                            {"name", "empty"},
                            {"obstacles", nlohmann::json::array()},
                            {"actors",
                             {{{"id", "walker"},
                               {"start", {0, 0}},
                               {"goal", {goal_x, goal_z}},
                               {"height", 1.75},
                               {"speed", 1.35}}}}};
    return Write("scene.json", scene.dump(1));
  }

  fs::path tool_;
  fs::path dir_;
};

// A planted-feet sway: the hips move forward and back and bob, and each leg follows by an exact
// planar two-bone solution, so the ankles and balls stay where they are. Knee angles are returned
// (degrees) so that the checker's knee flexion can be compared.
Clip PlantedSway(const Skeleton& skeleton, const body::Body& body, double& peak_knee_deg) {
  Clip clip;
  clip.fps = 50.0;
  const double thigh = body.leg_length - body.knee_height;
  const double shank = body.knee_height - body.ankle_height;
  peak_knee_deg = 0.0;
  for (int f = 0; f < 100; ++f) {
    const double phase = 2.0 * kPi * f / 50.0;
    Pose pose;
    pose.root_position = {0.0, body.leg_length - 0.06 - 0.03 * std::cos(phase),
                          0.08 * std::sin(phase)};
    pose.rotations.assign(skeleton.joints.size(), Quat::Identity());
    for (const char* side : {"Left", "Right"}) {
      const std::string s = side;
      // Hip joint and (fixed) ankle in the sagittal plane: d from hip to ankle.
      const double dy = body.ankle_height - pose.root_position.y();
      const double dz = 0.0 - pose.root_position.z();
      const double reach = std::hypot(dy, dz);
      const double down = std::atan2(dz, -dy);  // angle of d from straight down, toward +Z
      const double at_hip =
          std::acos((thigh * thigh + reach * reach - shank * shank) / (2.0 * thigh * reach));
      const double alpha = down + at_hip;  // thigh from straight down, toward +Z (knee forward)
      const Vec3 knee = Vec3(0, -std::cos(alpha), std::sin(alpha)) * thigh;
      const Vec3 to_ankle = Vec3(0, dy, dz) - knee;
      const double beta = std::atan2(to_ankle.z(), -to_ankle.y());  // shank from straight down
      // Rx(-a) turns straight down (0, -1, 0) to (0, -cos a, sin a).
      pose.rotations[skeleton.Find(s + "UpLeg")] = About(Vec3::UnitX(), RadToDeg(-alpha));
      pose.rotations[skeleton.Find(s + "Leg")] = About(Vec3::UnitX(), RadToDeg(alpha - beta));
      pose.rotations[skeleton.Find(s + "Foot")] = About(Vec3::UnitX(), RadToDeg(beta));
      peak_knee_deg = std::max(peak_knee_deg, RadToDeg(alpha - beta));
    }
    clip.frames.push_back(pose);
  }
  return clip;
}

TEST_F(BvhCheckTest, CheckerReadsOurFileAndSeesPlantedFeet) {
  const body::Body body = body::MakeBody(1.75, 1.35).value();
  const Skeleton skeleton = animation::MakeSkeleton(body);
  double peak_knee_deg = 0.0;
  const Clip clip = PlantedSway(skeleton, body, peak_knee_deg);
  // Our own FK first: the feet really are still.
  const std::vector<Vec3> first = Fk(skeleton, clip.frames.front());
  for (const Pose& pose : clip.frames) {
    const std::vector<Vec3> p = Fk(skeleton, pose);
    for (const char* name : {"LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase"}) {
      const int j = skeleton.Find(name);
      ASSERT_LT((p[j] - first[j]).norm(), kTight) << name;
    }
  }
  const fs::path bvh = Write("walker.bvh", BvhToText(skeleton, clip));
  const double goal_x = 3.0, goal_z = 4.0;
  const fs::path scene = WriteScene(goal_x, goal_z);
  int exit_code = 0;
  const std::string out =
      Run("python3 " + Quote(tool_) + " " + Quote(bvh) + " " + Quote(scene), exit_code);
  ASSERT_EQ(exit_code, 0) << out;
  const nlohmann::json report = nlohmann::json::parse(out, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << out;
  ASSERT_FALSE(report.contains("error")) << out;
  EXPECT_EQ(report["frames"], clip.frames.size());
  EXPECT_EQ(report["units"], "m");
  EXPECT_NEAR(report["frame_time"].get<double>(), 1.0 / clip.fps, 1e-8);
  // Its own FK: each foot one long contact, with no sliding.
  EXPECT_EQ(report["contacts"]["Left"], 1);
  EXPECT_EQ(report["contacts"]["Right"], 1);
  ASSERT_TRUE(report["skate_mm_max"].is_number()) << out;
  // Not exactly 0: the file's rounding (0.1 um, 1e-6 degrees) jitters the ball of the foot by
  // about 0.1 um a frame, and skate sums that over the contact.
  EXPECT_NEAR(report["skate_mm_max"].get<double>(), 0.0, 0.05);
  EXPECT_NEAR(report["knee_flexion_peak_deg"].get<double>(), peak_knee_deg, 1e-3);
  const Vec3 hips = clip.frames.back().root_position;
  EXPECT_NEAR(report["goal_distance_m"].get<double>(),
              std::hypot(hips.x() - goal_x, hips.z() - goal_z), 1e-6);
}

TEST_F(BvhCheckTest, CheckerForwardKinematicsAgreesWithOurs) {
  // bvhcheck.py's own parse_bvh and fk on random rotations: every joint and end site within 1e-6 m.
  const Skeleton skeleton = MakeTestSkeleton();
  const Clip clip = RandomClip(skeleton, 20, 99);
  const fs::path bvh = Write("random.bvh", BvhToText(skeleton, clip));
  const fs::path script =
      Write("fk.py",
            "import json, sys\n"
            "sys.path.insert(0, sys.argv[1])\n"
            "import bvhcheck\n"
            "root, joints, dt, frames = bvhcheck.parse_bvh(open(sys.argv[2]).read())\n"
            "print(json.dumps([bvhcheck.fk(joints, f) for f in frames]))\n");
  int exit_code = 0;
  const std::string out =
      Run("python3 -B " + Quote(script) + " " + Quote(tool_.parent_path()) + " " + Quote(bvh),
          exit_code);
  ASSERT_EQ(exit_code, 0) << out;
  const nlohmann::json frames = nlohmann::json::parse(out, nullptr, false);
  ASSERT_TRUE(frames.is_array()) << out;
  ASSERT_EQ(frames.size(), clip.frames.size());
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    const std::vector<Vec3> ours = Fk(skeleton, clip.frames[f]);
    std::size_t end_site = skeleton.joints.size();
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
      const animation::Joint& joint = skeleton.joints[j];
      auto check = [&](const std::string& key, const Vec3& expected) {
        ASSERT_TRUE(frames[f].contains(key)) << key;
        const auto& v = frames[f][key];
        const Vec3 theirs(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
        EXPECT_LT((theirs - expected).norm(), kRoundTrip) << "frame " << f << " " << key;
      };
      check(joint.name, ours[j]);
      if (joint.has_end_site) check(joint.name + "_end", ours[end_site++]);
    }
  }
}

}  // namespace
}  // namespace tauwalk::io
