#include "tauwalk/io/bvh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "tauwalk/core/assert.h"

namespace tauwalk::io {
namespace {

using animation::Clip;
using animation::Joint;
using animation::Pose;
using animation::Quat;
using animation::Skeleton;

// Decimals written. Metres to 0.1 um and degrees to 1e-6 (2e-8 m at the end of a 1 m limb): well
// below anything visible, and a round trip reproduces joint positions to ~1e-7 m.
constexpr int kLengthDecimals = 7;
constexpr int kAngleDecimals = 6;
// Line-based readers and Blender derive the frame rate from Frame Time; 8 decimals keep 1/fps
// exact to 5e-9 s (DEPENDENCIES.md: "Frame Time with >= 8 decimals").
constexpr int kFrameTimeDecimals = 8;

constexpr const char* kRootChannels =
    "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation";
constexpr const char* kJointChannels = "CHANNELS 3 Zrotation Xrotation Yrotation";

// ---------------------------------------------------------------------------------------- writing

// Fixed notation (no exponent, which not every BVH reader takes), '.' whatever the locale.
void AppendFixed(std::string& out, double value, int decimals, bool trim) {
  TAUWALK_ASSERT(std::isfinite(value));
  // 309 integer digits is the most a finite double has in fixed notation.
  std::array<char, 400> buffer;
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                          std::chars_format::fixed, decimals);
  TAUWALK_ASSERT(error == std::errc());
  std::string_view text(buffer.data(), static_cast<std::size_t>(end - buffer.data()));
  if (trim) {
    TAUWALK_ASSERT(decimals > 0);  // so there is a '.' to stop at
    // Trailing zeros carry nothing and make motion lines twice as long: 0.1250000 -> 0.125.
    while (text.back() == '0') text.remove_suffix(1);
    if (text.back() == '.') text.remove_suffix(1);
    if (text == "-0") text = "0";
  }
  out += text;
}

void AppendVector(std::string& out, const Vec3& v) {
  for (int axis = 0; axis < 3; ++axis) {
    out += ' ';
    AppendFixed(out, v[axis], kLengthDecimals, true);
  }
}

void Indent(std::string& out, int depth) { out.append(static_cast<std::size_t>(depth), '\t'); }

// Euler angles (z, x, y) [rad] with R = Rz(z) Rx(x) Ry(y), the channel order, continuous with
// `previous`. Eigen gives one triple; (z + pi, pi - x, y + pi) is the same rotation. Of the two,
// each angle moved by whole turns to lie nearest the previous frame's, the one that moves least
// wins.
Eigen::Vector3d ZxyAngles(const Quat& q, const Eigen::Vector3d& previous) {
  const Eigen::Vector3d first = q.normalized().toRotationMatrix().eulerAngles(2, 0, 1);
  const Eigen::Vector3d second(first[0] + kPi, kPi - first[1], first[2] + kPi);
  Eigen::Vector3d best = first;
  double best_cost = -1.0;
  for (Eigen::Vector3d candidate : {first, second}) {
    for (int i = 0; i < 3; ++i) {
      candidate[i] += 2.0 * kPi * std::round((previous[i] - candidate[i]) / (2.0 * kPi));
    }
    const double cost = (candidate - previous).cwiseAbs().sum();
    if (best_cost < 0.0 || cost < best_cost) {
      best = candidate;
      best_cost = cost;
    }
  }
  return best;
}

// --------------------------------------------------------------------------------------- reading

struct Line {
  int number = 0;                       // 1-based, as editors count
  std::vector<std::string_view> words;  // whitespace-separated
};

std::vector<Line> SplitLines(std::string_view text) {
  std::vector<Line> lines;
  int number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t stop = text.find('\n', start);
    if (stop == std::string_view::npos) stop = text.size();
    ++number;
    Line line;
    line.number = number;
    const std::string_view content = text.substr(start, stop - start);
    std::size_t i = 0;
    while (i < content.size()) {
      while (i < content.size() && std::isspace(static_cast<unsigned char>(content[i]))) ++i;
      std::size_t j = i;
      while (j < content.size() && !std::isspace(static_cast<unsigned char>(content[j]))) ++j;
      if (j > i) line.words.push_back(content.substr(i, j - i));
      i = j;
    }
    if (!line.words.empty()) lines.push_back(std::move(line));
    start = stop + 1;
  }
  return lines;
}

Error LineError(int line, const std::string& message) {
  return Error{ErrorCode::kSyntax, "", "", "line " + std::to_string(line) + ": " + message};
}

Error Unsupported(int line, const std::string& message) {
  return Error{ErrorCode::kUnsupported, "", "", "line " + std::to_string(line) + ": " + message};
}

bool ParseNumber(std::string_view word, double& value) {
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  return error == std::errc() && end == word.data() + word.size() && std::isfinite(value);
}

bool ParseCount(std::string_view word, long& value) {
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  return error == std::errc() && end == word.data() + word.size() && value >= 0;
}

// One channel: a position or rotation about an axis.
struct Channel {
  bool position = false;
  int axis = 0;  // 0 = X, 1 = Y, 2 = Z
};

bool ParseChannel(std::string_view word, Channel& channel) {
  if (word.size() != 9 || (word[0] != 'X' && word[0] != 'Y' && word[0] != 'Z')) return false;
  const std::string_view kind = word.substr(1);
  if (kind != "position" && kind != "rotation") return false;
  channel.axis = word[0] - 'X';
  channel.position = kind == "position";
  return true;
}

class Parser {
 public:
  explicit Parser(std::string_view text) : lines_(SplitLines(text)) {}

  Result<BvhAnimation> Run() {
    if (auto status = ParseHierarchy(); !status) return status.errors();
    if (auto status = ParseMotion(); !status) return status.errors();
    return std::move(result_);
  }

 private:
  // The next line, or nullptr at the end of the text.
  const Line* Next() { return next_ < lines_.size() ? &lines_[next_++] : nullptr; }
  int LastLineNumber() const { return lines_.empty() ? 1 : lines_.back().number; }

  // The next line must be exactly `words`.
  Status Expect(std::initializer_list<std::string_view> words, const char* what) {
    const Line* line = Next();
    if (line == nullptr) {
      return LineError(LastLineNumber(),
                       std::string("expected ") + what + ", got the end of the file");
    }
    if (!std::equal(line->words.begin(), line->words.end(), words.begin(), words.end())) {
      return LineError(line->number, std::string("expected ") + what + " alone on its line");
    }
    return {};
  }

  // "OFFSET x y z"
  Status ExpectOffset(Vec3& offset) {
    const Line* line = Next();
    if (line == nullptr) {
      return LineError(LastLineNumber(), "expected OFFSET, got the end of the file");
    }
    if (line->words.size() != 4 || line->words[0] != "OFFSET") {
      return LineError(line->number, "expected OFFSET and three numbers");
    }
    for (int axis = 0; axis < 3; ++axis) {
      if (!ParseNumber(line->words[1 + axis], offset[axis])) {
        return LineError(line->number, "expected a finite number, got '" +
                                           std::string(line->words[1 + axis]) + "'");
      }
    }
    return {};
  }

  // "CHANNELS n name...": the root takes 3 positions and 3 rotations, other joints 3 rotations.
  Status ExpectChannels(bool root) {
    const Line* line = Next();
    if (line == nullptr) {
      return LineError(LastLineNumber(), "expected CHANNELS, got the end of the file");
    }
    long count = 0;
    if (line->words.size() < 2 || line->words[0] != "CHANNELS" ||
        !ParseCount(line->words[1], count) ||
        line->words.size() != static_cast<std::size_t>(count) + 2) {
      return LineError(line->number, "expected CHANNELS, a count and that many channel names");
    }
    std::vector<Channel> channels;
    std::array<int, 3> positions{}, rotations{};
    for (std::size_t i = 2; i < line->words.size(); ++i) {
      Channel channel;
      if (!ParseChannel(line->words[i], channel)) {
        return LineError(line->number, "unknown channel '" + std::string(line->words[i]) + "'");
      }
      ++(channel.position ? positions : rotations)[channel.axis];
      channels.push_back(channel);
    }
    for (int axis = 0; axis < 3; ++axis) {
      if (rotations[axis] != 1 || positions[axis] != (root ? 1 : 0)) {
        return Unsupported(
            line->number,
            root ? "expected the root to have Xposition Yposition Zposition and "
                   "Xrotation Yrotation Zrotation, each once"
                 : "expected a joint to have Xrotation Yrotation Zrotation, each once");
      }
    }
    channels_.push_back(std::move(channels));
    return {};
  }

  Status ParseHierarchy() {
    if (auto status = Expect({"HIERARCHY"}, "HIERARCHY"); !status) return status;
    std::vector<int> open;  // joints whose '{' has been read and '}' not yet
    std::vector<bool> has_children;
    Skeleton& skeleton = result_.skeleton;
    while (true) {
      const Line* line = Next();
      if (line == nullptr) {
        return LineError(LastLineNumber(), "the hierarchy ends before its last '}'");
      }
      const std::string_view keyword = line->words[0];
      if (keyword == "ROOT" || keyword == "JOINT") {
        const bool root = keyword == "ROOT";
        if (root && !skeleton.joints.empty()) {
          return Unsupported(line->number, "expected a single ROOT");
        }
        if (!root && open.empty()) return LineError(line->number, "JOINT outside the ROOT");
        if (line->words.size() != 2) {
          return LineError(line->number, "expected " + std::string(keyword) + " and a name");
        }
        if (!root && skeleton.joints[open.back()].has_end_site) {
          return LineError(line->number, "a joint with an End Site cannot have child joints");
        }
        Joint joint;
        joint.name = std::string(line->words[1]);
        joint.parent = root ? -1 : open.back();
        if (!root) has_children[open.back()] = true;
        skeleton.joints.push_back(std::move(joint));
        has_children.push_back(false);
        if (auto status = Expect({"{"}, "'{'"); !status) return status;
        open.push_back(static_cast<int>(skeleton.joints.size()) - 1);
        if (auto status = ExpectOffset(skeleton.joints.back().offset); !status) return status;
        if (auto status = ExpectChannels(root); !status) return status;
      } else if (keyword == "End" && line->words.size() == 2 && line->words[1] == "Site") {
        if (open.empty()) return LineError(line->number, "End Site outside a joint");
        Joint& parent = skeleton.joints[open.back()];
        if (has_children[open.back()] || parent.has_end_site) {
          return LineError(line->number, "an End Site is only allowed once, on a leaf joint");
        }
        if (auto status = Expect({"{"}, "'{'"); !status) return status;
        if (auto status = ExpectOffset(parent.end_site); !status) return status;
        if (auto status = Expect({"}"}, "'}'"); !status) return status;
        parent.has_end_site = true;
      } else if (keyword == "}" && line->words.size() == 1) {
        if (open.empty()) return LineError(line->number, "'}' without its '{'");
        const Joint& joint = skeleton.joints[open.back()];
        if (!has_children[open.back()] && !joint.has_end_site) {
          return LineError(line->number, "expected an End Site on leaf joint '" + joint.name + "'");
        }
        open.pop_back();
        if (open.empty()) return {};
      } else {
        return LineError(line->number,
                         "expected JOINT, End Site or '}', got '" + std::string(keyword) + "'");
      }
    }
  }

  Status ParseMotion() {
    if (auto status = Expect({"MOTION"}, "MOTION"); !status) return status;
    const Line* line = Next();
    long frames = 0;
    if (line == nullptr || line->words.size() != 2 || line->words[0] != "Frames:" ||
        !ParseCount(line->words[1], frames)) {
      return LineError(line ? line->number : LastLineNumber(), "expected 'Frames:' and a count");
    }
    line = Next();
    double frame_time = 0.0;
    if (line == nullptr || line->words.size() != 3 || line->words[0] != "Frame" ||
        line->words[1] != "Time:" || !ParseNumber(line->words[2], frame_time) ||
        !(frame_time > 0.0)) {
      return LineError(line ? line->number : LastLineNumber(),
                       "expected 'Frame Time:' and a time > 0");
    }
    Clip& clip = result_.clip;
    clip.fps = 1.0 / frame_time;
    // Frame Time is written rounded (8 decimals from us): when a whole frame rate would have been
    // written as this very Frame Time, that rate is what was meant.
    const double whole = std::round(clip.fps);
    if (whole > 0.0 && std::abs(1.0 / whole - frame_time) <= 0.5e-8 * (1.0 + 1e-9)) {
      clip.fps = whole;
    }

    const std::size_t n = result_.skeleton.joints.size();
    std::size_t channel_count = 0;
    for (const auto& channels : channels_) channel_count += channels.size();
    std::vector<double> values(channel_count);
    // Not more than the lines left: a wrong count must not make us allocate for it.
    clip.frames.reserve(std::min(static_cast<std::size_t>(frames), lines_.size() - next_));
    for (long f = 0; f < frames; ++f) {
      line = Next();
      if (line == nullptr) {
        return LineError(LastLineNumber(), "'Frames: " + std::to_string(frames) + "' but only " +
                                               std::to_string(f) + " motion lines");
      }
      if (line->words.size() != channel_count) {
        return LineError(line->number, "expected " + std::to_string(channel_count) +
                                           " numbers (one per channel), got " +
                                           std::to_string(line->words.size()));
      }
      for (std::size_t i = 0; i < channel_count; ++i) {
        if (!ParseNumber(line->words[i], values[i])) {
          return LineError(line->number,
                           "expected a finite number, got '" + std::string(line->words[i]) + "'");
        }
      }
      Pose pose;
      pose.rotations.resize(n);
      std::size_t k = 0;
      for (std::size_t j = 0; j < n; ++j) {
        Quat rotation = Quat::Identity();
        for (const Channel& channel : channels_[j]) {
          const double value = values[k++];
          if (channel.position) {
            pose.root_position[channel.axis] = value;
          } else {
            // Intrinsic rotations in channel order: R = R_first * R_second * R_third.
            rotation =
                rotation * Quat(Eigen::AngleAxisd(DegToRad(value), Vec3::Unit(channel.axis)));
          }
        }
        pose.rotations[j] = rotation.normalized();
      }
      clip.frames.push_back(std::move(pose));
    }
    if (const Line* extra = Next()) {
      return LineError(extra->number,
                       "more motion lines than 'Frames: " + std::to_string(frames) + "'");
    }
    return {};
  }

  std::vector<Line> lines_;
  std::size_t next_ = 0;
  std::vector<std::vector<Channel>> channels_;  // per joint, in file order
  BvhAnimation result_;
};

// Writes the HIERARCHY section and returns the joints in the order it wrote them: depth first from
// the root, the order of the channels on every motion line.
std::vector<int> AppendHierarchy(const Skeleton& skeleton, std::string& out) {
  const std::size_t n = skeleton.joints.size();
  TAUWALK_ASSERT(n > 0 && skeleton.joints[0].parent == -1);
  std::vector<std::vector<int>> children(n);
  for (std::size_t i = 1; i < n; ++i) {
    const int parent = skeleton.joints[i].parent;
    TAUWALK_ASSERT(parent >= 0 && parent < static_cast<int>(i));
    children[parent].push_back(static_cast<int>(i));
  }

  // Depth-first order from the root: the order joints appear in the file, and so in motion lines.
  std::vector<int> order;
  order.reserve(n);
  out += "HIERARCHY\n";
  // Explicit stack of (joint, next child to visit), so a deep chain cannot overflow the call stack.
  std::vector<std::pair<int, std::size_t>> stack{{0, 0}};
  while (!stack.empty()) {
    auto& [joint_index, next_child] = stack.back();
    const Joint& joint = skeleton.joints[joint_index];
    const int depth = static_cast<int>(stack.size()) - 1;
    if (next_child == 0) {
      // Readers split lines on whitespace: a name must be one word.
      TAUWALK_ASSERT(!joint.name.empty() &&
                     joint.name.find_first_of(" \t\r\n") == std::string::npos);
      order.push_back(joint_index);
      Indent(out, depth);
      out += depth == 0 ? "ROOT " : "JOINT ";
      out += joint.name;
      out += '\n';
      Indent(out, depth);
      out += "{\n";
      Indent(out, depth + 1);
      out += "OFFSET";
      AppendVector(out, joint.offset);
      out += '\n';
      Indent(out, depth + 1);
      out += depth == 0 ? kRootChannels : kJointChannels;
      out += '\n';
    }
    const std::vector<int>& kids = children[joint_index];
    if (next_child < kids.size()) {
      const int child = kids[next_child++];
      stack.emplace_back(child, 0);  // invalidates joint_index / next_child: not used after this
      continue;
    }
    // An End Site on every leaf (readers derive the last bone's length from it); none elsewhere.
    TAUWALK_ASSERT(kids.empty() || !joint.has_end_site);
    if (kids.empty()) {
      Indent(out, depth + 1);
      out += "End Site\n";
      Indent(out, depth + 1);
      out += "{\n";
      Indent(out, depth + 2);
      out += "OFFSET";
      AppendVector(out, joint.has_end_site ? joint.end_site : Vec3::Zero());
      out += '\n';
      Indent(out, depth + 1);
      out += "}\n";
    }
    Indent(out, depth);
    out += "}\n";
    stack.pop_back();
  }
  TAUWALK_ASSERT(order.size() == n);  // one root: every joint reached from joint 0
  return order;
}

// Writes the MOTION section: one line per frame, the root position then each joint's rotation as
// Z, X, Y angles in `order`, each chosen nearest the last frame's so that the curves stay smooth.
void AppendMotion(const Clip& clip, std::span<const int> order, std::string& out) {
  const std::size_t n = order.size();
  out += "MOTION\nFrames: ";
  out += std::to_string(clip.frames.size());
  out += "\nFrame Time: ";
  AppendFixed(out, 1.0 / clip.fps, kFrameTimeDecimals, false);
  out += '\n';
  std::vector<Eigen::Vector3d> previous(n, Eigen::Vector3d::Zero());
  std::string line;
  for (const animation::Pose& pose : clip.frames) {
    TAUWALK_ASSERT(pose.rotations.size() == n);
    line.clear();
    AppendVector(line, pose.root_position);
    for (const int j : order) {
      const Quat& q = pose.rotations[j];
      TAUWALK_ASSERT(std::abs(q.squaredNorm() - 1.0) < 1e-6);
      previous[j] = ZxyAngles(q, previous[j]);
      for (int i = 0; i < 3; ++i) {
        line += ' ';
        AppendFixed(line, RadToDeg(previous[j][i]), kAngleDecimals, true);
      }
    }
    // Every number was written after a space; the line starts without one.
    out.append(line, 1);
    out += '\n';
  }
}

}  // namespace

std::string BvhToText(const Skeleton& skeleton, const Clip& clip) {
  TAUWALK_ASSERT(clip.fps > 0.0 && std::isfinite(clip.fps));
  std::string out;
  const std::vector<int> order = AppendHierarchy(skeleton, out);
  AppendMotion(clip, order, out);
  return out;
}

Result<BvhAnimation> ParseBvh(std::string_view text) { return Parser(text).Run(); }

}  // namespace tauwalk::io
