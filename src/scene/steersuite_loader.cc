// SteerSuite test cases into tauwalk scenes. The reading is in two stages: the XML is read into a
// plain description of the case (CaseSpec: every element checked, nothing placed yet), and only if
// nothing is wrong with it are the random things placed and the scene built and validated. The
// format is SteerSuite's TestCaseSchema.xsd plus what the public cases really use (see
// /work/shared/scenarios/steersuite/README.md and docs/formats.md).
#include "tauwalk/scene/steersuite_loader.h"

#include <tinyxml2.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "scene/file_text.h"
#include "scene/scene_validation.h"
#include "scene/steersuite_placement.h"
#include "tauwalk/core/number_text.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::scene {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

constexpr std::string_view kRootName = "SteerBenchTestCase";

// The largest numAgents / numObstacles read: far above the public cases (5000), low enough that a
// typo cannot make the reader allocate without end.
constexpr std::uint64_t kMaxCount = 100000;
// Random candidates tried for one agent, obstacle or target before the region counts as too full.
constexpr int kMaxTries = 10000;

// ---- The case as read --------------------------------------------------------------------------

// An axis-aligned box as SteerSuite writes one (`xmin xmax ymin ymax zmin zmax`): a box obstacle,
// the world's bounds, or a region agents, obstacles or targets are drawn in. [m] [world]
struct AxisAlignedBox {
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0, zmin = 0, zmax = 0;
};

// A region given with a min above its max (office-complex.xml: zmin -40, zmax -50) means the
// interval between the two, as a uniform draw between them gives. Regions only: a box <obstacle>
// with its bounds the wrong way round is an error.
AxisAlignedBox Ordered(AxisAlignedBox b) {
  if (b.xmin > b.xmax) std::swap(b.xmin, b.xmax);
  if (b.ymin > b.ymax) std::swap(b.ymin, b.ymax);
  if (b.zmin > b.zmax) std::swap(b.zmin, b.zmax);
  return b;
}

// An <x> <y> <z> triple, or <random>true</random>.
struct Triple {
  bool random = false;
  double x = 0, y = 0, z = 0;
};

struct GoalSpec {
  const XMLElement* element = nullptr;
  std::optional<Vec2> target;            // unset: a random target
  std::optional<AxisAlignedBox> region;  // seekAxisAlignedBoxRegion: where random targets are drawn
  double desired_speed = 0.0;            // [m/s] > 0
};

// An <agent> (count 1) or an <agentRegion> (count numAgents).
struct AgentSpec {
  const XMLElement* element = nullptr;
  std::uint64_t stream = 0;  // ordinal of the element among the root's children
  std::size_t count = 1;
  std::optional<AxisAlignedBox> region;  // agentRegion only
  std::optional<Vec2> position;          // <agent> with a fixed position
  bool random_direction = false;
  Vec2 direction = Vec2::Zero();  // [x, z]; zero: no facing given
  double radius = 0.5;            // SteerSuite's disc radius, for placement only [m] > 0
  std::vector<GoalSpec> goals;
};

struct ObstacleRegionSpec {
  std::uint64_t stream = 0;
  std::size_t count = 0;
  AxisAlignedBox region;
  double size = 0;    // side of each square [m]
  double height = 0;  // [m]
};

// An obstacle as the file gives it: one fixed obstacle, or a region of random squares.
struct ObstacleItem {
  const XMLElement* element = nullptr;
  std::optional<ObstacleDesc> fixed;
  std::optional<ObstacleRegionSpec> region;
};

struct CaseSpec {
  std::string name;
  AxisAlignedBox world;
  const XMLElement* world_element = nullptr;
  std::vector<ObstacleItem> obstacles;
  std::vector<AgentSpec> agents;
};

// ---- Small text helpers ------------------------------------------------------------------------

std::string_view Trim(std::string_view text) {
  const auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

std::string Where(const XMLElement* element) {
  return "line " + std::to_string(element->GetLineNum()) + ": <" + element->Name() + ">";
}

std::string Tag(std::string_view name) { return "<" + std::string(name) + ">"; }

std::string Quote(std::string_view text) {
  constexpr std::size_t kMaxQuoted = 40;
  if (text.size() > kMaxQuoted) return "\"" + std::string(text.substr(0, kMaxQuoted - 3)) + "...\"";
  return "\"" + std::string(text) + "\"";
}

template <std::size_t N>
std::string NameList(const std::array<std::string_view, N>& names) {
  std::string list;
  for (const std::string_view name : names) {
    if (!list.empty()) list += ", ";
    list += name;
  }
  return list;
}

template <std::size_t N>
bool Contains(const std::array<std::string_view, N>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// A SteerSuite file may begin with comments followed by an XML declaration (the licence header
// was prepended to files that had one: concentric-circles, dragon_age). XML allows a declaration
// only at the very start, and tinyxml2 refuses it elsewhere; such a late declaration is blanked
// out here (with spaces, keeping the line breaks, so that line numbers stay right).
std::string BlankLateDeclaration(std::string_view text) {
  std::string out(text);
  std::size_t i = 0;
  bool after_comment = false;
  for (;;) {
    while (i < out.size() && std::isspace(static_cast<unsigned char>(out[i])) != 0) ++i;
    if (out.compare(i, 4, "<!--") != 0) break;
    const std::size_t end = out.find("-->", i + 4);
    if (end == std::string::npos) return out;  // the parser reports the open comment
    i = end + 3;
    after_comment = true;
  }
  if (!after_comment || out.compare(i, 5, "<?xml") != 0 || i + 5 >= out.size()) return out;
  const char next = out[i + 5];
  if (next != '?' && std::isspace(static_cast<unsigned char>(next)) == 0) return out;
  const std::size_t end = out.find("?>", i);
  if (end == std::string::npos) return out;
  for (std::size_t k = i; k < end + 2; ++k) {
    if (out[k] != '\n' && out[k] != '\r') out[k] = ' ';
  }
  return out;
}

std::string XmlErrorText(tinyxml2::XMLError error) {
  switch (error) {
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
      return "an element's tag could not be read";
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      return "an attribute could not be read";
    case tinyxml2::XML_ERROR_PARSING_TEXT:
      return "text could not be read (text outside the root element?)";
    case tinyxml2::XML_ERROR_PARSING_CDATA:
      return "a CDATA section could not be read";
    case tinyxml2::XML_ERROR_PARSING_COMMENT:
      return "a comment is not closed";
    case tinyxml2::XML_ERROR_PARSING_DECLARATION:
      return "a declaration (<?xml ...?>) is misplaced or malformed";
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN:
      return "a <!...> construct could not be read";
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
      return "the document is empty";
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      return "an element is closed by a different end tag, or not at all";
    default:
      return "the text is not well-formed XML";
  }
}

// ---- Reading the case --------------------------------------------------------------------------

// The children of one element by name, once each.
using Fields = std::map<std::string, const XMLElement*, std::less<>>;

class CaseReader {
 public:
  explicit CaseReader(const std::string& source_name) : source_name_(source_name) {}

  void Read(const XMLElement* root, CaseSpec* spec) {
    if (std::string_view(root->Name()) != kRootName) {
      Report(ErrorCode::kSchema, root,
             "expected the root element <SteerBenchTestCase> of a SteerSuite test case, got " +
                 Tag(root->Name()));
      return;
    }
    const XMLElement* header = nullptr;
    std::uint64_t ordinal = 0;
    for (const XMLElement* e = root->FirstChildElement(); e != nullptr;
         e = e->NextSiblingElement(), ++ordinal) {
      const std::string_view name = e->Name();
      if (name == "header") {
        if (header != nullptr) {
          Report(ErrorCode::kSchema, e,
                 "expected one <header>, got another (first at line " +
                     std::to_string(header->GetLineNum()) + ")");
          continue;
        }
        header = e;
        ReadHeader(e, spec);
      } else if (name == "suggestedCameraView") {
        // A camera for SteerSuite's viewer: "purely information, not part of the test case
        // initial conditions" (SteerSuite's EXAMPLE.xml).
      } else if (name == "obstacle") {
        ReadBoxObstacle(e, spec);
      } else if (name == "orientedBoxObstacle") {
        ReadOrientedBox(e, spec);
      } else if (name == "circleObstacle") {
        ReadCircle(e, spec);
      } else if (name == "obstacleRegion") {
        ReadObstacleRegion(e, ordinal, spec);
      } else if (name == "agent" || name == "agentRegion") {
        ReadAgent(e, ordinal, name == "agentRegion", spec);
      } else if (name == "orientedWallObstacle" || name == "polygonObstacle") {
        Report(ErrorCode::kUnsupported, e,
               "obstacle type " + Tag(name) +
                   " is not supported (supported obstacles: obstacle, orientedBoxObstacle, "
                   "circleObstacle, obstacleRegion)");
      } else if (name == "agentEmitter") {
        Report(ErrorCode::kUnsupported, e,
               "<agentEmitter> is not supported: tauwalk scenes have a fixed set of actors "
               "(supported: agent, agentRegion)");
      } else {
        Report(ErrorCode::kSchema, e,
               "unknown element " + Tag(name) +
                   " in <SteerBenchTestCase> (expected one of: header, suggestedCameraView, "
                   "obstacle, orientedBoxObstacle, circleObstacle, obstacleRegion, agent, "
                   "agentRegion)");
      }
    }
    if (header == nullptr) {
      Report(ErrorCode::kSchema, root, "missing <header> (with <name> and <worldBounds>)");
    }
  }

  std::vector<Error>& errors() { return errors_; }

 private:
  void Report(ErrorCode code, const XMLElement* at, std::string message) {
    errors_.push_back({code, source_name_, Where(at), std::move(message)});
  }

  // Reads the child elements of `parent`. `known` are the ones the caller reads; `ignored` are
  // accepted and have no meaning for tauwalk. Anything else, and a repeated child, is an error.
  template <std::size_t N, std::size_t M = 0>
  Fields ReadFields(const XMLElement* parent, const std::array<std::string_view, N>& known,
                    const std::array<std::string_view, M>& ignored = {}) {
    Fields fields;
    for (const XMLElement* e = parent->FirstChildElement(); e != nullptr;
         e = e->NextSiblingElement()) {
      const std::string_view name = e->Name();
      if (!Contains(known, name) && !Contains(ignored, name)) {
        std::string expected = NameList(known);
        if constexpr (M > 0) expected += ", " + NameList(ignored);
        Report(ErrorCode::kSchema, e,
               "unknown element " + Tag(name) + " in " + Tag(parent->Name()) +
                   " (expected one of: " + expected + ")");
        continue;
      }
      const auto [it, inserted] = fields.emplace(std::string(name), e);
      if (!inserted) {
        Report(ErrorCode::kSchema, e,
               "repeated " + Tag(name) + " in " + Tag(parent->Name()) + " (first at line " +
                   std::to_string(it->second->GetLineNum()) + ")");
      }
    }
    return fields;
  }

  const XMLElement* Require(const Fields& fields, const XMLElement* parent, std::string_view name,
                            std::string_view expected) {
    const auto it = fields.find(name);
    if (it != fields.end()) return it->second;
    Report(ErrorCode::kSchema, parent,
           "missing " + Tag(name) + " (expected " + std::string(expected) + ")");
    return nullptr;
  }

  static const XMLElement* Optional(const Fields& fields, std::string_view name) {
    const auto it = fields.find(name);
    return it != fields.end() ? it->second : nullptr;
  }

  // What an element holds in place of the text expected: "nothing", "<x>".
  static std::string FoundInstead(const XMLElement* element) {
    if (const XMLElement* child = element->FirstChildElement())
      return "element " + Tag(child->Name());
    return "nothing";
  }

  std::optional<double> Number(const XMLElement* element, std::string_view expected = "a number") {
    if (element == nullptr) return std::nullopt;
    const char* raw = element->GetText();
    if (raw == nullptr) {
      Report(ErrorCode::kSchema, element,
             "expected " + std::string(expected) + ", got " + FoundInstead(element));
      return std::nullopt;
    }
    const std::string_view text = Trim(raw);
    double value = 0.0;
    // from_chars: locale-independent, and it must use up the whole text.
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
      Report(ErrorCode::kInvalidValue, element,
             "expected " + std::string(expected) + ", got " + Quote(text));
      return std::nullopt;
    }
    return value;
  }

  // A number that must be > 0.
  std::optional<double> Positive(const XMLElement* element, std::string_view what) {
    const std::optional<double> value = Number(element, what);
    if (!value.has_value()) return std::nullopt;
    if (*value <= 0.0) {
      Report(ErrorCode::kInvalidValue, element,
             "expected " + std::string(what) + " > 0, got " + FormatNumber(*value));
      return std::nullopt;
    }
    return value;
  }

  std::optional<std::size_t> Count(const XMLElement* element) {
    if (element == nullptr) return std::nullopt;
    const std::string expected = "a whole number in [0, " + std::to_string(kMaxCount) + "]";
    const char* raw = element->GetText();
    if (raw == nullptr) {
      Report(ErrorCode::kSchema, element,
             "expected " + expected + ", got " + FoundInstead(element));
      return std::nullopt;
    }
    const std::string_view text = Trim(raw);
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value > kMaxCount) {
      Report(ErrorCode::kInvalidValue, element, "expected " + expected + ", got " + Quote(text));
      return std::nullopt;
    }
    return static_cast<std::size_t>(value);
  }

  // xsd:boolean.
  std::optional<bool> Bool(const XMLElement* element) {
    const char* raw = element->GetText();
    const std::string_view text = raw != nullptr ? Trim(raw) : std::string_view();
    if (text == "true" || text == "1") return true;
    if (text == "false" || text == "0") return false;
    Report(ErrorCode::kInvalidValue, element,
           "expected true or false, got " + (raw != nullptr ? Quote(text) : FoundInstead(element)));
    return std::nullopt;
  }

  // <x> <y> <z>, or (when `random_allowed`) <random>true</random>.
  std::optional<Triple> ReadTriple(const XMLElement* element, bool random_allowed) {
    if (element == nullptr) return std::nullopt;
    static constexpr std::array<std::string_view, 3> kXyz{"x", "y", "z"};
    static constexpr std::array<std::string_view, 1> kRandom{"random"};
    const Fields fields = ReadFields(element, kXyz, kRandom);
    Triple triple;
    if (const XMLElement* random = Optional(fields, "random")) {
      if (!random_allowed) {
        Report(ErrorCode::kSchema, random,
               "a random value is not allowed in this <" + std::string(element->Name()) +
                   "> (expected <x> <y> <z>)");
        return std::nullopt;
      }
      const std::optional<bool> flag = Bool(random);
      if (!flag.has_value()) return std::nullopt;
      const bool has_xyz = fields.size() > 1;
      if (*flag && has_xyz) {
        Report(ErrorCode::kSchema, element,
               "expected either <random>true</random> or <x> <y> <z>, got both");
        return std::nullopt;
      }
      if (*flag) {
        triple.random = true;
        return triple;
      }
    }
    const std::optional<double> x = Number(Require(fields, element, "x", "a number"));
    const std::optional<double> y = Number(Require(fields, element, "y", "a number"));
    const std::optional<double> z = Number(Require(fields, element, "z", "a number"));
    if (!x || !y || !z) return std::nullopt;
    triple.x = *x;
    triple.y = *y;
    triple.z = *z;
    return triple;
  }

  // xmin xmax ymin ymax zmin zmax, every one required.
  std::optional<AxisAlignedBox> ReadBounds(const XMLElement* element) {
    if (element == nullptr) return std::nullopt;
    static constexpr std::array<std::string_view, 6> kKeys{"xmin", "xmax", "ymin",
                                                           "ymax", "zmin", "zmax"};
    const Fields fields = ReadFields(element, kKeys);
    std::array<std::optional<double>, 6> values;
    for (std::size_t i = 0; i < kKeys.size(); ++i) {
      values[i] = Number(Require(fields, element, kKeys[i], "a number [m]"));
    }
    for (const std::optional<double>& value : values) {
      if (!value.has_value()) return std::nullopt;
    }
    return AxisAlignedBox{*values[0], *values[1], *values[2], *values[3], *values[4], *values[5]};
  }

  void ReadHeader(const XMLElement* header, CaseSpec* spec) {
    static constexpr std::array<std::string_view, 3> kKnown{"version", "name", "worldBounds"};
    static constexpr std::array<std::string_view, 2> kIgnored{"description", "passingCriteria"};
    const Fields fields = ReadFields(header, kKnown, kIgnored);
    if (const XMLElement* name = Optional(fields, "name")) {
      spec->name = name->GetText() != nullptr ? std::string(Trim(name->GetText())) : "";
    }
    // worldBounds matter only to random positions and targets, which check them then: some
    // generated cases carry impossible bounds (xmin -100, xmax -200) and no random element.
    spec->world_element = Require(fields, header, "worldBounds", "xmin xmax ymin ymax zmin zmax");
    if (const std::optional<AxisAlignedBox> world = ReadBounds(spec->world_element))
      spec->world = *world;
  }

  // A top above the ground, or the reason there is none. SteerSuite's collision tests ignore
  // heights, so a 0 m tall box is a wall to it (the border walls of forest.xml, urban.xml); tauwalk
  // obstacles are footprints extruded to their top, and one with no top cannot be walked around or
  // stepped over: refused rather than given a height the file does not have.
  bool CheckTop(const XMLElement* element, double top, std::string_view what) {
    if (top > 0.0) return true;
    Report(ErrorCode::kUnsupported, element,
           "an obstacle with no height (" + std::string(what) + " " + FormatNumber(top) +
               "): SteerSuite's collisions ignore heights, so it is a wall there, but a tauwalk "
               "obstacle is its footprint raised to a top above the ground (> 0 m)");
    return false;
  }

  void ReadBoxObstacle(const XMLElement* e, CaseSpec* spec) {
    const std::optional<AxisAlignedBox> b = ReadBounds(e);
    if (!b.has_value()) return;
    bool ok = true;
    if (!(b->xmin < b->xmax) || !(b->zmin < b->zmax)) {
      Report(ErrorCode::kInvalidValue, e,
             "expected xmin < xmax and zmin < zmax, got x " + FormatNumber(b->xmin) + ".." +
                 FormatNumber(b->xmax) + ", z " + FormatNumber(b->zmin) + ".." +
                 FormatNumber(b->zmax));
      ok = false;
    }
    if (!CheckTop(e, b->ymax, "ymax")) {
      ok = false;
    } else if (!(b->ymin < b->ymax)) {
      Report(ErrorCode::kInvalidValue, e,
             "expected ymin < ymax, got ymin " + FormatNumber(b->ymin) + ", ymax " +
                 FormatNumber(b->ymax));
      ok = false;
    }
    if (!ok) return;
    // SteerSuite y is up and the ground is x, z: the footprint is [xmin, xmax] × [zmin, zmax] and
    // the top ymax. A raised box (ymin > 0) is taken down to the ground: tauwalk obstacles stand on
    // it (nothing in the public cases is raised).
    AddBox(e, {0.5 * (b->xmin + b->xmax), 0.5 * (b->zmin + b->zmax)},
           {b->xmax - b->xmin, b->zmax - b->zmin}, b->ymax, 0.0, spec);
  }

  // A box standing on the ground: `size` along its own x and z, turned by `yaw_deg`.
  static void AddBox(const XMLElement* e, Vec2 center, Vec2 size, double height, double yaw_deg,
                     CaseSpec* spec) {
    ObstacleDesc box;
    box.shape = Shape::kBox;
    box.center = center;
    box.size = size;
    box.height = height;
    box.yaw_deg = yaw_deg;
    spec->obstacles.push_back({e, box, std::nullopt});
  }

  void ReadOrientedBox(const XMLElement* e, CaseSpec* spec) {
    static constexpr std::array<std::string_view, 3> kKnown{"thetaY", "size", "position"};
    const Fields fields = ReadFields(e, kKnown);
    const std::optional<double> theta =
        Number(Require(fields, e, "thetaY", "a rotation about +Y [deg]"), "a rotation [deg]");
    const XMLElement* size_element =
        Require(fields, e, "size", "<x> <y> <z>: extents, y the height");
    const std::optional<Triple> size = ReadTriple(size_element, false);
    const std::optional<Triple> position =
        ReadTriple(Require(fields, e, "position", "<x> <y> <z>: the centre of the base"), false);
    if (!theta || !size || !position) return;
    if (!(size->x > 0.0) || !(size->y > 0.0) || !(size->z > 0.0)) {
      Report(ErrorCode::kInvalidValue, size_element,
             "expected x, y and z > 0, got " + FormatNumber(size->x) + ", " +
                 FormatNumber(size->y) + ", " + FormatNumber(size->z));
      return;
    }
    // SteerSuite builds it from position.y up to position.y + size.y.
    const double top = position->y + size->y;
    if (!CheckTop(e, top, "position y + size y")) return;
    // thetaY turns the box's local frame about +Y by SteerSuite's rotateInXZPlane:
    //   x' = x·cos θ + z·sin θ,  z' = z·cos θ − x·sin θ,
    // which takes +X to (cos θ, −sin θ): right-handed about +Y, +X turning toward −Z, exactly
    // tauwalk's yaw (RotateByYaw). So yaw_deg = thetaY, sign and all.
    AddBox(e, {position->x, position->z}, {size->x, size->z}, top, *theta, spec);
  }

  void ReadCircle(const XMLElement* e, CaseSpec* spec) {
    static constexpr std::array<std::string_view, 3> kKnown{"radius", "height", "position"};
    const Fields fields = ReadFields(e, kKnown);
    const std::optional<double> radius =
        Positive(Require(fields, e, "radius", "a radius [m]"), "a radius");
    const std::optional<double> height =
        Positive(Require(fields, e, "height", "a height [m]"), "a height");
    const std::optional<Triple> position =
        ReadTriple(Require(fields, e, "position", "<x> <y> <z>: the centre of the base"), false);
    if (!radius || !height || !position) return;
    const double top = position->y + *height;  // SteerSuite: from position.y up by height
    if (!CheckTop(e, top, "position y + height")) return;
    ObstacleDesc cylinder;
    cylinder.shape = Shape::kCylinder;
    cylinder.center = {position->x, position->z};
    cylinder.radius = *radius;
    cylinder.height = top;
    spec->obstacles.push_back({e, cylinder, std::nullopt});
  }

  void ReadObstacleRegion(const XMLElement* e, std::uint64_t ordinal, CaseSpec* spec) {
    static constexpr std::array<std::string_view, 4> kKnown{"numObstacles", "regionBounds",
                                                            "obstacleSize", "obstacleHeight"};
    const Fields fields = ReadFields(e, kKnown);
    const std::optional<std::size_t> count = Count(Require(fields, e, "numObstacles", "a count"));
    const XMLElement* bounds_element =
        Require(fields, e, "regionBounds", "xmin xmax ymin ymax zmin zmax");
    std::optional<AxisAlignedBox> region = ReadBounds(bounds_element);
    if (region.has_value()) region = Ordered(*region);
    const std::optional<double> size =
        Positive(Require(fields, e, "obstacleSize", "the side of each square [m]"), "a side");
    const XMLElement* height_element = Require(fields, e, "obstacleHeight", "a height [m]");
    const std::optional<double> height = Number(height_element, "a height");
    if (!count || !region || !size || !height) return;
    if (!CheckTop(height_element, *height, "obstacleHeight")) return;
    if (*count > 0 &&
        (region->xmax - region->xmin < *size || region->zmax - region->zmin < *size)) {
      Report(ErrorCode::kInvalidValue, bounds_element,
             "expected a region at least obstacleSize " + FormatNumber(*size) +
                 " wide in x and z, got x " + FormatNumber(region->xmin) + ".." +
                 FormatNumber(region->xmax) + ", z " + FormatNumber(region->zmin) + ".." +
                 FormatNumber(region->zmax));
      return;
    }
    spec->obstacles.push_back(
        {e, std::nullopt, ObstacleRegionSpec{ordinal, *count, *region, *size, *height}});
  }

  void ReadAgent(const XMLElement* e, std::uint64_t ordinal, bool is_region, CaseSpec* spec) {
    AgentSpec agent;
    agent.element = e;
    agent.stream = ordinal;
    static constexpr std::array<std::string_view, 3> kAgentKnown{"name", "initialConditions",
                                                                 "goalSequence"};
    static constexpr std::array<std::string_view, 4> kRegionKnown{
        "numAgents", "regionBounds", "initialConditions", "goalSequence"};
    const Fields fields = is_region ? ReadFields(e, kRegionKnown) : ReadFields(e, kAgentKnown);
    bool ok = true;
    if (is_region) {
      const std::optional<std::size_t> count = Count(Require(fields, e, "numAgents", "a count"));
      const XMLElement* bounds_element =
          Require(fields, e, "regionBounds", "xmin xmax ymin ymax zmin zmax");
      const std::optional<AxisAlignedBox> region = ReadBounds(bounds_element);
      ok = count.has_value() && region.has_value();
      if (ok) {
        agent.count = *count;
        agent.region = Ordered(*region);
      }
    }
    // The agent's <name> is not kept: tauwalk ids must be unique, and SteerSuite's names repeat
    // ("A" for every agent of dragon_age/brc100d).
    ok &= ReadInitialConditions(
        Require(fields, e, "initialConditions", "radius, position, direction, speed"), !is_region,
        &agent);
    ok &= ReadGoals(Require(fields, e, "goalSequence", "one or more goals"), &agent);
    if (ok) spec->agents.push_back(std::move(agent));
  }

  bool ReadInitialConditions(const XMLElement* e, bool has_position, AgentSpec* agent) {
    if (e == nullptr) return false;
    static constexpr std::array<std::string_view, 4> kAgentKnown{"radius", "position", "direction",
                                                                 "speed"};
    static constexpr std::array<std::string_view, 3> kRegionKnown{"radius", "direction", "speed"};
    const Fields fields = has_position ? ReadFields(e, kAgentKnown) : ReadFields(e, kRegionKnown);
    const std::optional<double> radius =
        Positive(Require(fields, e, "radius", "the agent's radius [m]"), "a radius");
    std::optional<Triple> position;
    if (has_position)
      position = ReadTriple(Require(fields, e, "position", "<x> <y> <z> or <random>"), true);
    const std::optional<Triple> direction =
        ReadTriple(Require(fields, e, "direction", "<x> <y> <z> or <random>"), true);
    // The initial speed (0 in every public case) is checked and not used: tauwalk actors set off
    // at their walking speed.
    const XMLElement* speed_element = Require(fields, e, "speed", "the initial speed [m/s]");
    const std::optional<double> speed = Number(speed_element, "a speed [m/s]");
    if (speed.has_value() && *speed < 0.0) {
      Report(ErrorCode::kInvalidValue, speed_element,
             "expected a speed >= 0, got " + FormatNumber(*speed));
      return false;
    }
    if (!radius || (has_position && !position) || !direction || !speed) return false;
    agent->radius = *radius;
    if (has_position && !position->random) agent->position = Vec2(position->x, position->z);
    agent->random_direction = direction->random;
    if (!direction->random) agent->direction = {direction->x, direction->z};
    return true;
  }

  bool ReadGoals(const XMLElement* e, AgentSpec* agent) {
    if (e == nullptr) return false;
    bool ok = true;
    for (const XMLElement* goal = e->FirstChildElement(); goal != nullptr;
         goal = goal->NextSiblingElement()) {
      const std::string_view name = goal->Name();
      if (name == "seekStaticTarget" || name == "seekAxisAlignedBoxRegion") {
        std::optional<GoalSpec> spec = ReadTargetGoal(goal, name == "seekAxisAlignedBoxRegion");
        if (spec.has_value()) {
          agent->goals.push_back(std::move(*spec));
        } else {
          ok = false;
        }
      } else if (name == "fleeStaticTarget" || name == "seekDynamicTarget" ||
                 name == "fleeDynamicTarget" || name == "flowStaticDirection" ||
                 name == "flowDynamicDirection" || name == "idle") {
        Report(ErrorCode::kUnsupported, goal,
               "goal type " + Tag(name) +
                   " is not supported: tauwalk actors walk to fixed points (supported goals: "
                   "seekStaticTarget, seekAxisAlignedBoxRegion)");
        ok = false;
      } else {
        Report(ErrorCode::kSchema, goal,
               "unknown goal type " + Tag(name) +
                   " in <goalSequence> (expected one of: seekStaticTarget, "
                   "seekAxisAlignedBoxRegion, fleeStaticTarget, seekDynamicTarget, "
                   "fleeDynamicTarget, flowStaticDirection, flowDynamicDirection, idle)");
        ok = false;
      }
    }
    if (ok && agent->goals.empty()) {
      Report(ErrorCode::kSchema, e, "expected at least one goal, got none");
      return false;
    }
    return ok;
  }

  // seekStaticTarget, or seekAxisAlignedBoxRegion (`box_region`): walk to a target location.
  std::optional<GoalSpec> ReadTargetGoal(const XMLElement* e, bool box_region) {
    static constexpr std::array<std::string_view, 5> kKnown{
        "targetLocation", "desiredSpeed", "timeDuration", "random", "goalRegionBounds"};
    // Written by SteerSuite's case generator and editors into static goals, where they say
    // nothing about where to walk: targetDirection and flowType belong to flow goals (and are
    // 0 / empty in every public case); state and Behaviour pick and tune SteerSuite's steering AI,
    // and tauwalk walks by its own model.
    static constexpr std::array<std::string_view, 4> kIgnored{"targetDirection", "flowType",
                                                              "state", "Behaviour"};
    const Fields fields = ReadFields(e, kKnown, kIgnored);
    GoalSpec goal;
    goal.element = e;
    bool ok = true;
    if (!box_region && Optional(fields, "goalRegionBounds") != nullptr) {
      Report(ErrorCode::kSchema, Optional(fields, "goalRegionBounds"),
             "<goalRegionBounds> belongs to seekAxisAlignedBoxRegion, not " + Tag(e->Name()));
      ok = false;
    }
    if (box_region) {
      goal.region =
          ReadBounds(Require(fields, e, "goalRegionBounds", "xmin xmax ymin ymax zmin zmax"));
      ok &= goal.region.has_value();
      if (goal.region.has_value()) goal.region = Ordered(*goal.region);
    }
    const XMLElement* location_element =
        Require(fields, e, "targetLocation", "<x> <y> <z> or <random>true</random>");
    const std::optional<Triple> location = ReadTriple(location_element, true);
    ok &= location.has_value();
    // <random>true</random> directly in the goal asks for a random target too.
    bool random = location.has_value() && location->random;
    if (const XMLElement* flag = Optional(fields, "random")) {
      const std::optional<bool> value = Bool(flag);
      ok &= value.has_value();
      random = random || value.value_or(false);
    }
    const std::optional<double> speed =
        Positive(Require(fields, e, "desiredSpeed", "a walking speed [m/s]"), "a speed");
    ok &= speed.has_value();
    // How long SteerSuite lets an agent try; tauwalk actors walk until they arrive or the run's
    // --max-time. Checked, not used.
    if (const XMLElement* duration = Optional(fields, "timeDuration"))
      ok &= Number(duration).has_value();
    if (!ok) return std::nullopt;
    goal.desired_speed = *speed;
    if (!random) {
      goal.target = Vec2(location->x, location->z);
      if (goal.region.has_value()) {
        const AxisAlignedBox& r = *goal.region;
        if (goal.target->x() < r.xmin || goal.target->x() > r.xmax || goal.target->y() < r.zmin ||
            goal.target->y() > r.zmax) {
          Report(ErrorCode::kInvalidValue, location_element,
                 "expected a target inside <goalRegionBounds> (x " + FormatNumber(r.xmin) + ".." +
                     FormatNumber(r.xmax) + ", z " + FormatNumber(r.zmin) + ".." +
                     FormatNumber(r.zmax) + "), got " + FormatPoint(*goal.target));
          return std::nullopt;
        }
      }
    }
    return goal;
  }

  const std::string& source_name_;
  std::vector<Error> errors_;
};

// ---- Placing and building ----------------------------------------------------------------------

struct Disc {
  Vec2 center;
  double radius;
};

bool DiscsOverlap(const Disc& a, const Disc& b) {
  // Written out (not squaredNorm()), like the overlap tests of steersuite_placement.cc: the same
  // rounding everywhere.
  const double dx = a.center.x() - b.center.x(), dz = a.center.y() - b.center.y();
  const double reach = a.radius + b.radius;
  return dx * dx + dz * dz < reach * reach;
}

// Builds the scene from a case with nothing wrong in it: places every random thing,
// deterministically (each element draws from its own SplitMix64 stream, in file order), and names
// everything.
class CaseBuilder {
 public:
  CaseBuilder(const std::string& source_name, const CaseSpec& spec,
              const SteerSuiteOptions& options)
      : source_name_(source_name), spec_(spec), options_(options) {}

  bool Build(SceneDesc* scene) {
    scene->name = spec_.name;
    PlaceObstacles(scene);
    if (!errors_.empty()) return false;
    // Random starts keep clear of every fixed start, wherever its agent is in the file.
    for (const AgentSpec& agent : spec_.agents) {
      if (agent.position.has_value()) agent_discs_.push_back({*agent.position, agent.radius});
    }
    for (const AgentSpec& agent : spec_.agents) {
      if (!PlaceAgents(agent, scene)) return false;
    }
    return true;
  }

  std::vector<Error>& errors() { return errors_; }
  // The element each obstacle and actor of the scene came from, by index.
  const std::vector<const XMLElement*>& obstacle_origins() const { return obstacle_origins_; }
  const std::vector<const XMLElement*>& actor_origins() const { return actor_origins_; }

 private:
  void Report(ErrorCode code, const XMLElement* at, std::string message) {
    errors_.push_back({code, source_name_, Where(at), std::move(message)});
  }

  void PlaceObstacles(SceneDesc* scene) {
    // What random squares must stay clear of: every fixed obstacle (wherever it is in the file),
    // and the fixed starts and targets of agents, so that a region cannot bury a walker or a goal.
    std::vector<ObstacleDesc> fixed;
    for (const ObstacleItem& item : spec_.obstacles) {
      if (item.fixed.has_value()) fixed.push_back(*item.fixed);
    }
    std::vector<Disc> keep_clear;
    for (const AgentSpec& agent : spec_.agents) {
      if (agent.position.has_value()) keep_clear.push_back({*agent.position, agent.radius});
      for (const GoalSpec& goal : agent.goals) {
        if (goal.target.has_value()) keep_clear.push_back({*goal.target, agent.radius});
      }
    }
    std::vector<ObstacleDesc> placed;  // region squares so far, of every region
    for (const ObstacleItem& item : spec_.obstacles) {
      if (item.fixed.has_value()) {
        Add(*item.fixed, item.element, scene);
        continue;
      }
      const ObstacleRegionSpec& region = *item.region;
      steersuite::SplitMix64 random(steersuite::StreamSeed(options_.seed, region.stream));
      const double half = 0.5 * region.size;
      for (std::size_t i = 0; i < region.count; ++i) {
        bool done = false;
        for (int attempt = 0; attempt < kMaxTries && !done; ++attempt) {
          ObstacleDesc square;
          square.shape = Shape::kBox;
          square.center = {random.Uniform(region.region.xmin + half, region.region.xmax - half),
                           random.Uniform(region.region.zmin + half, region.region.zmax - half)};
          square.size = {region.size, region.size};
          square.height = region.height;
          const auto overlaps = [&](const ObstacleDesc& other) {
            return steersuite::FootprintsOverlap(square, other);
          };
          const auto covers = [&](const Disc& disc) {
            return steersuite::DiscOverlapsFootprint(disc.center, disc.radius, square);
          };
          if (std::any_of(fixed.begin(), fixed.end(), overlaps) ||
              std::any_of(placed.begin(), placed.end(), overlaps) ||
              std::any_of(keep_clear.begin(), keep_clear.end(), covers)) {
            continue;
          }
          placed.push_back(square);
          Add(square, item.element, scene);
          done = true;
        }
        if (!done) {
          Report(ErrorCode::kInvalidScene, item.element,
                 "could place only " + std::to_string(i) + " of " + std::to_string(region.count) +
                     " obstacles without overlap (" + std::to_string(kMaxTries) +
                     " tries for the next one): the region is too full");
          return;
        }
      }
    }
  }

  void Add(ObstacleDesc obstacle, const XMLElement* origin, SceneDesc* scene) {
    const std::size_t index = scene->obstacles.size();
    obstacle.id = (obstacle.shape == Shape::kBox ? "box_" : "cylinder_") + std::to_string(index);
    // SteerSuite's obstacles are its map, known in advance, walls however thin: all are planned,
    // except those low enough for the actors to step over (the paper's H / L < 0.4 with
    // L = 0.53 H, Winter: 0.37 m for 1.75 m), which are met on the way as the paper has it.
    obstacle.planned = obstacle.height >= 0.4 * 0.53 * options_.actor_height;
    scene->obstacles.push_back(std::move(obstacle));
    obstacle_origins_.push_back(origin);
  }

  bool WorldUsable(const XMLElement* needed_by) {
    const AxisAlignedBox& w = spec_.world;
    if (w.xmin < w.xmax && w.zmin < w.zmax) return true;
    Report(ErrorCode::kInvalidValue, needed_by,
           "a random position needs <worldBounds> with xmin < xmax and zmin < zmax (at line " +
               std::to_string(spec_.world_element->GetLineNum()) + "), got x " +
               FormatNumber(w.xmin) + ".." + FormatNumber(w.xmax) + ", z " + FormatNumber(w.zmin) +
               ".." + FormatNumber(w.zmax));
    return false;
  }

  bool Clear(const Disc& disc, const SceneDesc& scene) const {
    return std::none_of(scene.obstacles.begin(), scene.obstacles.end(), [&](const ObstacleDesc& o) {
      return steersuite::DiscOverlapsFootprint(disc.center, disc.radius, o);
    });
  }

  // A random point of `bounds` where the disc of `radius` touches no obstacle (and, when
  // `avoid_agents`, no agent): `what` names it in the error when the tries run out.
  std::optional<Vec2> RandomPoint(steersuite::SplitMix64& random, const AxisAlignedBox& bounds,
                                  double radius, bool avoid_agents, const SceneDesc& scene,
                                  const XMLElement* at, const std::string& what) {
    for (int attempt = 0; attempt < kMaxTries; ++attempt) {
      const Disc disc{
          {random.Uniform(bounds.xmin, bounds.xmax), random.Uniform(bounds.zmin, bounds.zmax)},
          radius};
      if (!Clear(disc, scene)) continue;
      if (avoid_agents &&
          std::any_of(agent_discs_.begin(), agent_discs_.end(),
                      [&](const Disc& other) { return DiscsOverlap(disc, other); })) {
        continue;
      }
      return disc.center;
    }
    Report(ErrorCode::kInvalidScene, at,
           "could not find a free place for " + what + " in " + std::to_string(kMaxTries) +
               " tries: the region is too full");
    return std::nullopt;
  }

  bool PlaceAgents(const AgentSpec& agent, SceneDesc* scene) {
    const bool random_start = !agent.position.has_value();
    if (random_start && !agent.region.has_value() && !WorldUsable(agent.element)) return false;
    const bool random_target = std::any_of(
        agent.goals.begin(), agent.goals.end(),
        [](const GoalSpec& g) { return !g.target.has_value() && !g.region.has_value(); });
    if (random_target && !WorldUsable(agent.element)) return false;

    steersuite::SplitMix64 random(steersuite::StreamSeed(options_.seed, agent.stream));
    for (std::size_t i = 0; i < agent.count; ++i) {
      ActorDesc actor;
      actor.id = "agent_" + std::to_string(scene->actors.size());
      if (random_start) {
        const std::string what = agent.region.has_value() ? "agent " + std::to_string(i + 1) +
                                                                " of " + std::to_string(agent.count)
                                                          : "the agent";
        const std::optional<Vec2> start =
            RandomPoint(random, agent.region.value_or(spec_.world), agent.radius, true, *scene,
                        agent.element, what);
        if (!start.has_value()) return false;
        actor.start = *start;
        agent_discs_.push_back({*start, agent.radius});
      } else {
        actor.start = *agent.position;
      }
      if (agent.random_direction) {
        actor.facing = random.UnitVector();
      } else if (agent.direction != Vec2::Zero()) {
        actor.facing = agent.direction;
      }
      std::vector<Vec2> targets;
      for (const GoalSpec& goal : agent.goals) {
        if (goal.target.has_value()) {
          targets.push_back(*goal.target);
          continue;
        }
        const std::optional<Vec2> target =
            RandomPoint(random, goal.region.value_or(spec_.world), agent.radius, false, *scene,
                        goal.element, "a random target");
        if (!target.has_value()) return false;
        targets.push_back(*target);
      }
      // The goal sequence becomes waypoints and a goal: every target but the last is a waypoint.
      actor.goal = targets.back();
      targets.pop_back();
      actor.waypoints = std::move(targets);
      actor.height = options_.actor_height;
      // SteerSuite's agents complete a target once within their own radius of it; several of
      // its cases send agents to one point, where the later ones stop beside the first.
      actor.goal_radius = std::min(agent.radius, kMaxGoalRadius);
      // And they leave the case once there: SteerBench scores an agent until it arrives.
      actor.leaves_at_goal = true;
      // One speed per actor: the first goal's desiredSpeed, clamped into the range ValidateScene
      // accepts (the public cases use 1.3 m/s; a generated one goes up to 1.8).
      actor.speed = std::clamp(agent.goals.front().desired_speed, kMinActorSpeed, kMaxActorSpeed);
      scene->actors.push_back(std::move(actor));
      actor_origins_.push_back(agent.element);
    }
    return true;
  }

  const std::string& source_name_;
  const CaseSpec& spec_;
  const SteerSuiteOptions& options_;
  std::vector<Disc> agent_discs_;  // starts placed or fixed so far
  std::vector<const XMLElement*> obstacle_origins_;
  std::vector<const XMLElement*> actor_origins_;
  std::vector<Error> errors_;
};

// ValidateScene speaks of the converted scene ("/actors/3/start"); the reader of the XML needs the
// element: each error is moved to the line of the agent or obstacle it concerns, and the message
// names the actor or obstacle by the id it was given.
Error ToXmlPlace(Error error, const SceneDesc& scene, const CaseBuilder& builder) {
  const auto index_after = [&](std::string_view prefix) -> std::optional<std::size_t> {
    if (!error.path.starts_with(prefix)) return std::nullopt;
    std::size_t index = 0;
    const char* begin = error.path.data() + prefix.size();
    const char* end = error.path.data() + error.path.size();
    const auto [stop, ec] = std::from_chars(begin, end, index);
    if (ec != std::errc() || (stop != end && *stop != '/')) return std::nullopt;
    return index;
  };
  if (const auto i = index_after("/actors/"); i && *i < builder.actor_origins().size()) {
    error.message = scene.actors[*i].id + ": " + error.message;
    error.path = Where(builder.actor_origins()[*i]);
  } else if (const auto k = index_after("/obstacles/");
             k && *k < builder.obstacle_origins().size()) {
    error.message = scene.obstacles[*k].id + ": " + error.message;
    error.path = Where(builder.obstacle_origins()[*k]);
  }
  return error;
}

}  // namespace

Result<SceneDesc> ParseSteerSuiteCase(std::string_view xml_text, const std::string& source_name,
                                      const SteerSuiteOptions& options) {
  const std::string text = BlankLateDeclaration(xml_text);
  XMLDocument document;
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    std::string message = "malformed XML: " + XmlErrorText(document.ErrorID());
    // tinyxml2 names the element it was in ("... Line number=2: XMLElement name=header").
    const std::string detail = document.ErrorStr();
    constexpr std::string_view kElement = "XMLElement name=";
    if (const std::size_t at = detail.find(kElement); at != std::string::npos) {
      message += " (in <" + detail.substr(at + kElement.size()) + ">)";
    }
    const int line = document.ErrorLineNum();
    return Error{ErrorCode::kSyntax, source_name, line > 0 ? "line " + std::to_string(line) : "",
                 std::move(message)};
  }
  const XMLElement* root = document.RootElement();
  if (root == nullptr) {
    return Error{ErrorCode::kSyntax, source_name, "",
                 "malformed XML: no root element (expected <SteerBenchTestCase>)"};
  }

  CaseSpec spec;
  CaseReader reader(source_name);
  reader.Read(root, &spec);
  if (!reader.errors().empty()) return std::move(reader.errors());

  SceneDesc scene;
  CaseBuilder builder(source_name, spec, options);
  if (!builder.Build(&scene)) return std::move(builder.errors());

  if (Status status = ValidateScene(scene, source_name); !status.ok()) {
    std::vector<Error> errors;
    for (const Error& error : status.errors()) errors.push_back(ToXmlPlace(error, scene, builder));
    return errors;
  }
  return scene;
}

Result<SceneDesc> LoadSteerSuiteFile(const std::string& path, const SteerSuiteOptions& options) {
  const Result<std::string> text = ReadFileText(path, "SteerSuite case");
  if (!text.ok()) return text.errors();
  return ParseSteerSuiteCase(text.value(), path, options);
}

bool IsSteerSuitePath(std::string_view path) {
  constexpr std::string_view kExtension = ".xml";
  if (path.size() <= kExtension.size()) return false;
  const std::string_view tail = path.substr(path.size() - kExtension.size());
  return std::equal(tail.begin(), tail.end(), kExtension.begin(), [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) == b;
  });
}

}  // namespace tauwalk::scene
