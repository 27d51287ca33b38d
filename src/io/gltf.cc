#include "tauwalk/io/gltf.h"

#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string_view>

namespace tauwalk::io {
namespace {

// glTF stores little-endian binary data; we copy our floats and integers as they are in memory.
static_assert(std::endian::native == std::endian::little,
              "glb writer assumes a little-endian host");

// Segment thickness of the actors' body, as fractions of the stature (the rest pose's highest
// point) so that a child is drawn as slim as an adult. Only a shape to see the motion by, not
// anthropometry: the torso's half breadth 0.085 H puts the shoulders about 0.26 H apart (the
// shoulder width of body.h).
constexpr double kTorsoHalfWidth = 0.085;  // [stature]
constexpr double kTorsoHalfDepth = 0.06;   // [stature]
constexpr double kHeadHalfSize = 0.05;     // [stature]
// A limb's half thickness is this fraction of its length, clamped to [min, max] of the stature.
constexpr double kLimbThicknessRatio = 0.12;
constexpr double kLimbMinHalf = 0.012;      // [stature]
constexpr double kLimbMaxHalf = 0.035;      // [stature]
constexpr double kLimbTaper = 0.75;         // Half thickness at the far end / at the near end.
constexpr double kMinSegmentLength = 1e-4;  // Shorter segments are not drawn (degenerate). [m]

// Colours: linear RGBA base colours.
constexpr std::array<double, 4> kTallColour = {0.45, 0.45, 0.47, 1.0};    // grey
constexpr std::array<double, 4> kMiddleColour = {0.33, 0.45, 0.30, 1.0};  // muted green
constexpr std::array<double, 4> kLowColour = {0.90, 0.45, 0.10, 1.0};     // orange
constexpr std::array<double, 4> kActorColour = {0.30, 0.50, 0.85, 1.0};   // blue

float F(double v) { return static_cast<float>(v); }

// A triangle mesh being built: flat arrays ready to be copied into the buffer.
struct MeshData {
  std::vector<float> positions;       // xyz per vertex
  std::vector<float> normals;         // xyz per vertex, unit
  std::vector<std::uint16_t> joints;  // 4 per vertex (skinned meshes only)
  std::vector<float> weights;         // 4 per vertex (skinned meshes only)
  std::vector<std::uint32_t> indices;

  std::uint32_t vertex_count() const { return static_cast<std::uint32_t>(positions.size() / 3); }

  std::uint32_t AddVertex(const Vec3& p, const Vec3& n) {
    const std::uint32_t index = vertex_count();
    const Vec3 unit = n.normalized();
    for (int k = 0; k < 3; ++k) {
      positions.push_back(F(p[k]));
      normals.push_back(F(unit[k]));
    }
    return index;
  }

  // A triangle facing `outward` (counter-clockwise seen from that side, glTF's front face).
  void AddTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, const Vec3& pa,
                   const Vec3& pb, const Vec3& pc, const Vec3& outward) {
    if ((pb - pa).cross(pc - pa).dot(outward) < 0.0) std::swap(b, c);
    indices.insert(indices.end(), {a, b, c});
  }

  // A flat planar quad (corners in order around it) facing away from `inside`.
  void AddFlatQuad(const std::array<Vec3, 4>& p, const Vec3& inside) {
    Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]);
    if (n.dot(p[0] - inside) < 0.0) n = -n;
    std::array<std::uint32_t, 4> v{};
    for (int k = 0; k < 4; ++k) v[k] = AddVertex(p[k], n);
    AddTriangle(v[0], v[1], v[2], p[0], p[1], p[2], n);
    AddTriangle(v[0], v[2], v[3], p[0], p[2], p[3], n);
  }

  // A convex hexahedron from its corners c[i + 2j + 4k] (i, j, k in {0, 1}: the two ends of each of
  // three directions), flat-shaded: 24 vertices, so each face has its own normal.
  void AddHexahedron(const std::array<Vec3, 8>& c) {
    Vec3 centre = Vec3::Zero();
    for (const Vec3& p : c) centre += p / 8.0;
    // Two faces per direction: i = 0 and 1, j = 0 and 1, k = 0 and 1.
    static constexpr std::array<std::array<int, 4>, 6> kFaces = {
        {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}}};
    for (const auto& f : kFaces) AddFlatQuad({c[f[0]], c[f[1]], c[f[2]], c[f[3]]}, centre);
  }
};

// An upright box in its own frame: footprint [-hx, hx] x [-hz, hz], from the ground to `height`.
MeshData BoxMesh(const Vec2& half_extents, double height) {
  MeshData mesh;
  std::array<Vec3, 8> c;
  for (int k = 0; k < 8; ++k) {
    c[k] = {(k & 1) ? half_extents.x() : -half_extents.x(), (k & 2) ? height : 0.0,
            (k & 4) ? half_extents.y() : -half_extents.y()};
  }
  mesh.AddHexahedron(c);
  return mesh;
}

// An upright cylinder about its own axis, from the ground to `height`: smooth sides, flat caps.
MeshData CylinderMesh(double radius, double height) {
  MeshData mesh;
  const Vec3 up = Vec3::UnitY();
  std::array<Vec3, kCylinderSegments + 1> rim;  // unit directions; the last repeats the first
  for (int i = 0; i <= kCylinderSegments; ++i) {
    const double a = 2.0 * kPi * (i % kCylinderSegments) / kCylinderSegments;
    rim[i] = {std::cos(a), 0.0, std::sin(a)};
  }
  // Sides: a pair of vertices (bottom, top) per rim point, normals pointing out radially.
  for (int i = 0; i < kCylinderSegments; ++i) {
    const Vec3 b0 = radius * rim[i], b1 = radius * rim[i + 1];
    const Vec3 t0 = b0 + height * up, t1 = b1 + height * up;
    const std::uint32_t vb0 = mesh.AddVertex(b0, rim[i]), vt0 = mesh.AddVertex(t0, rim[i]);
    const std::uint32_t vb1 = mesh.AddVertex(b1, rim[i + 1]), vt1 = mesh.AddVertex(t1, rim[i + 1]);
    const Vec3 out = rim[i] + rim[i + 1];
    mesh.AddTriangle(vb0, vb1, vt1, b0, b1, t1, out);
    mesh.AddTriangle(vb0, vt1, vt0, b0, t1, t0, out);
  }
  // Caps: a fan around a centre vertex each, facing up (top) and down (bottom).
  for (const double y : {height, 0.0}) {
    const Vec3 n = y > 0.0 ? up : Vec3(-up);
    const Vec3 centre = y * up;
    const std::uint32_t vc = mesh.AddVertex(centre, n);
    std::array<std::uint32_t, kCylinderSegments> v{};
    for (int i = 0; i < kCylinderSegments; ++i) v[i] = mesh.AddVertex(radius * rim[i] + centre, n);
    for (int i = 0; i < kCylinderSegments; ++i) {
      const int j = (i + 1) % kCylinderSegments;
      mesh.AddTriangle(vc, v[i], v[j], centre, radius * rim[i] + centre, radius * rim[j] + centre,
                       n);
    }
  }
  return mesh;
}

// A tapered box from `from` to `to` whose near end has half sizes (side, depth) and far end those
// times `taper`, all its vertices weighted to `joint`. The side axis is the world X direction made
// perpendicular to the segment (the body's left-right for upright segments), or Z when the segment
// runs along X (the arms).
void AddSegment(const Vec3& from, const Vec3& to, double half_side, double half_depth, double taper,
                std::uint16_t joint, MeshData& mesh) {
  const Vec3 axis = (to - from).normalized();
  Vec3 side = Vec3::UnitX() - axis.dot(Vec3::UnitX()) * axis;
  if (side.norm() < 0.3) side = Vec3::UnitZ() - axis.dot(Vec3::UnitZ()) * axis;
  side.normalize();
  const Vec3 depth = axis.cross(side);
  std::array<Vec3, 8> c;
  for (int k = 0; k < 8; ++k) {
    const bool far = (k & 4) != 0;
    const double s = far ? taper : 1.0;
    c[k] = (far ? to : from) + ((k & 1) ? s * half_side : -s * half_side) * side +
           ((k & 2) ? s * half_depth : -s * half_depth) * depth;
  }
  const std::uint32_t first = mesh.vertex_count();
  mesh.AddHexahedron(c);
  for (std::uint32_t v = first; v < mesh.vertex_count(); ++v) {
    mesh.joints.insert(mesh.joints.end(), {joint, 0, 0, 0});
    mesh.weights.insert(mesh.weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
  }
}

bool IsTorsoJoint(std::string_view name) { return name == "Hips" || name.starts_with("Spine"); }

// The actor's body in its rest pose (world positions `rest`, joints then end sites in joint order,
// as ForwardKinematics lays them out).
MeshData BodyMesh(const animation::Skeleton& skeleton, const std::vector<Vec3>& rest) {
  double stature = 0.0;
  for (const Vec3& p : rest) stature = std::max(stature, p.y());
  MeshData mesh;
  const auto add = [&](int joint, const Vec3& from, const Vec3& to, std::string_view child) {
    const double length = (to - from).norm();
    if (length < kMinSegmentLength) return;
    const std::string& name = skeleton.joints[joint].name;
    const auto index = static_cast<std::uint16_t>(joint);
    if (IsTorsoJoint(name) && (child.starts_with("Spine") || child == "Neck")) {
      AddSegment(from, to, kTorsoHalfWidth * stature, kTorsoHalfDepth * stature, 1.0, index, mesh);
    } else if (name == "Head") {
      AddSegment(from, to, kHeadHalfSize * stature, kHeadHalfSize * stature, 0.9, index, mesh);
    } else {
      const double half =
          std::clamp(kLimbThicknessRatio * length, kLimbMinHalf * stature, kLimbMaxHalf * stature);
      AddSegment(from, to, half, half, kLimbTaper, index, mesh);
    }
  };
  const int n = static_cast<int>(skeleton.joints.size());
  int end_site = n;  // index into `rest` of the next end site
  for (int j = 0; j < n; ++j) {
    const animation::Joint& joint = skeleton.joints[j];
    if (joint.parent >= 0) add(joint.parent, rest[joint.parent], rest[j], joint.name);
    if (joint.has_end_site) add(j, rest[j], rest[end_site++], "");
  }
  // A lone joint without an end site has no segment: give it a small cube, since glTF has no
  // empty meshes.
  if (mesh.indices.empty()) {
    const double half = 0.05;
    AddSegment(rest[0] - Vec3(0, half, 0), rest[0] + Vec3(0, half, 0), half, half, 1.0, 0, mesh);
  }
  return mesh;
}

// Rest-pose world positions: joints, then end sites in joint order. All rest rotations are
// identity, so a position is the sum of the offsets up the chain.
std::vector<Vec3> RestPositions(const animation::Skeleton& skeleton) {
  std::vector<Vec3> out(skeleton.joints.size());
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const animation::Joint& joint = skeleton.joints[j];
    out[j] = joint.parent < 0 ? joint.offset : out[joint.parent] + joint.offset;
  }
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    if (skeleton.joints[j].has_end_site) out.push_back(out[j] + skeleton.joints[j].end_site);
  }
  return out;
}

// The glTF model and its one binary buffer, being filled.
class GlbBuilder {
 public:
  GlbBuilder() {
    model_.asset.version = "2.0";
    model_.asset.generator = "tauwalk";
    // Named, so that even an empty scene is written as an object (tinygltf writes null otherwise).
    model_.scenes.emplace_back().name = "tauwalk";
    model_.defaultScene = 0;
  }

  tinygltf::Model& model() { return model_; }

  int AddNode(tinygltf::Node node, bool at_root) {
    const int index = static_cast<int>(model_.nodes.size());
    model_.nodes.push_back(std::move(node));
    if (at_root) model_.scenes[0].nodes.push_back(index);
    return index;
  }

  int AddMaterial(const std::string& name, const std::array<double, 4>& colour) {
    tinygltf::Material m;
    m.name = name;
    m.pbrMetallicRoughness.baseColorFactor.assign(colour.begin(), colour.end());
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = 0.9;
    model_.materials.push_back(std::move(m));
    return static_cast<int>(model_.materials.size()) - 1;
  }

  // Appends the bytes of `values` as a buffer view starting on a 4-byte boundary (the glTF rule for
  // every accessor's data). `target` is 0 for data that is not vertex data or indices: the
  // validator rejects a target on animation and inverse-bind-matrix views.
  template <typename T>
  int AddView(const std::vector<T>& values, int target) {
    while (bin_.size() % 4 != 0) bin_.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = bin_.size();
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    bin_.resize(bin_.size() + view.byteLength);
    std::memcpy(bin_.data() + view.byteOffset, values.data(), view.byteLength);
    model_.bufferViews.push_back(std::move(view));
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

  // A float accessor of `components` per element (type a TINYGLTF_TYPE_*), with min and max when
  // asked (computed from the float values themselves, as the validator compares them).
  int AddFloats(const std::vector<float>& values, int type, int components, int target,
                bool with_bounds) {
    tinygltf::Accessor a;
    a.bufferView = AddView(values, target);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = type;
    a.count = values.size() / components;
    if (with_bounds) {
      a.minValues.assign(components, 0.0);
      a.maxValues.assign(components, 0.0);
      for (std::size_t i = 0; i < values.size(); ++i) {
        const std::size_t k = i % components;
        const double v = values[i];
        if (i < static_cast<std::size_t>(components) || v < a.minValues[k]) a.minValues[k] = v;
        if (i < static_cast<std::size_t>(components) || v > a.maxValues[k]) a.maxValues[k] = v;
      }
    }
    return PushAccessor(std::move(a));
  }

  int AddIndices(const std::vector<std::uint32_t>& indices, std::uint32_t vertex_count) {
    tinygltf::Accessor a;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = indices.size();
    if (vertex_count <= 0xFFFF) {
      const std::vector<std::uint16_t> narrow(indices.begin(), indices.end());
      a.bufferView = AddView(narrow, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
      a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    } else {
      a.bufferView = AddView(indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
      a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    }
    return PushAccessor(std::move(a));
  }

  // A mesh with one triangle primitive; skinned when `mesh.joints` is filled.
  int AddMesh(const std::string& name, const MeshData& mesh, int material) {
    tinygltf::Primitive p;
    p.mode = TINYGLTF_MODE_TRIANGLES;
    p.material = material;
    p.attributes["POSITION"] =
        AddFloats(mesh.positions, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    p.attributes["NORMAL"] =
        AddFloats(mesh.normals, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    if (!mesh.joints.empty()) {
      tinygltf::Accessor joints;
      joints.bufferView = AddView(mesh.joints, TINYGLTF_TARGET_ARRAY_BUFFER);
      joints.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
      joints.type = TINYGLTF_TYPE_VEC4;
      joints.count = mesh.joints.size() / 4;
      p.attributes["JOINTS_0"] = PushAccessor(std::move(joints));
      p.attributes["WEIGHTS_0"] =
          AddFloats(mesh.weights, TINYGLTF_TYPE_VEC4, 4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    }
    p.indices = AddIndices(mesh.indices, mesh.vertex_count());
    tinygltf::Mesh m;
    m.name = name;
    m.primitives.push_back(std::move(p));
    model_.meshes.push_back(std::move(m));
    return static_cast<int>(model_.meshes.size()) - 1;
  }

  Result<std::vector<std::uint8_t>> Finish() {
    if (!bin_.empty()) {
      while (bin_.size() % 4 != 0) bin_.push_back(0);
      tinygltf::Buffer buffer;
      buffer.data = std::move(bin_);
      model_.buffers.push_back(std::move(buffer));
    }
    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model_, out, /*prettyPrint=*/false, /*writeBinary=*/true)) {
      return Error{ErrorCode::kIo, "", "", "tinygltf could not write the glb"};
    }
    const std::string bytes = std::move(out).str();
    return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
  }

  int PushAccessor(tinygltf::Accessor a) {
    model_.accessors.push_back(std::move(a));
    return static_cast<int>(model_.accessors.size()) - 1;
  }

 private:
  tinygltf::Model model_;
  std::vector<unsigned char> bin_;
};

bool IsFiniteVec(const Vec3& v) { return v.allFinite(); }

void CheckActor(const GltfActor& actor, std::size_t index, std::vector<Error>& errors) {
  const std::string at = "/actors/" + std::to_string(index);
  const auto fail = [&](const std::string& path, const std::string& message) {
    errors.push_back(Error{ErrorCode::kInvalidValue, "", at + path, message});
  };
  if (actor.name.empty()) fail("/name", "expected a non-empty name");
  const auto& joints = actor.skeleton.joints;
  if (joints.empty()) {
    fail("/skeleton/joints", "expected at least one joint");
    return;
  }
  if (joints.size() > 0xFFFF) fail("/skeleton/joints", "expected at most 65535 joints");
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const std::string jp = "/skeleton/joints/" + std::to_string(j);
    const int parent = joints[j].parent;
    if (j == 0 && parent != -1) fail(jp + "/parent", "expected -1: joint 0 is the root");
    if (j > 0 && (parent < 0 || parent >= static_cast<int>(j))) {
      fail(jp + "/parent", "expected an earlier joint's index, got " + std::to_string(parent));
    }
    if (!IsFiniteVec(joints[j].offset)) fail(jp + "/offset", "expected finite numbers");
    if (joints[j].has_end_site && !IsFiniteVec(joints[j].end_site)) {
      fail(jp + "/end_site", "expected finite numbers");
    }
  }
  const animation::Clip& clip = actor.clip;
  if (!(std::isfinite(clip.fps) && clip.fps > 0.0)) fail("/clip/fps", "expected a number > 0");
  if (clip.frames.empty()) fail("/clip/frames", "expected at least one frame");
  // Key times are stored as floats and must rise strictly (glTF). They stop doing so past 2^24
  // frames, or when 1 / fps underflows; the gap between the last two is the first to vanish.
  const std::size_t n = clip.frames.size();
  if (n >= 2 && std::isfinite(clip.fps) && clip.fps > 0.0 &&
      !(F(static_cast<double>(n - 1) / clip.fps) > F(static_cast<double>(n - 2) / clip.fps))) {
    fail("/clip/fps", "frame times are not distinct as 32-bit floats at this fps and length");
  }
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    const animation::Pose& pose = clip.frames[f];
    const std::string fp = "/clip/frames/" + std::to_string(f);
    if (!IsFiniteVec(pose.root_position)) fail(fp + "/root_position", "expected finite numbers");
    if (pose.rotations.size() != joints.size()) {
      fail(fp + "/rotations", "expected " + std::to_string(joints.size()) + " rotations, got " +
                                  std::to_string(pose.rotations.size()));
      continue;
    }
    for (std::size_t j = 0; j < pose.rotations.size(); ++j) {
      const animation::Quat& q = pose.rotations[j];
      if (!q.coeffs().allFinite() || q.norm() < 1e-9) {
        fail(fp + "/rotations/" + std::to_string(j), "expected a finite non-zero quaternion");
      }
    }
  }
}

// Obstacle kinds, drawn in one material each.
enum Kind { kTall = 0, kMiddle = 1, kLow = 2 };

Kind KindOf(const world::Obstacle& o) {
  if (o.planned || o.height >= kTallHeight) return kTall;
  return o.height > kKneeHeight ? kMiddle : kLow;
}

// `materials` holds each kind's material index, -1 until the first obstacle of that kind adds it
// (an unused material would be reported by the validator).
void AddObstacle(const world::Obstacle& o, std::array<int, 3>& materials, GlbBuilder& b) {
  const bool box = o.shape == scene::Shape::kBox;
  const MeshData mesh = box ? BoxMesh(o.half_extents, o.height) : CylinderMesh(o.radius, o.height);
  const Kind kind = KindOf(o);
  if (materials[kind] < 0) {
    static constexpr std::array<const char*, 3> kNames = {"tall", "obstacle", "low"};
    static constexpr std::array<std::array<double, 4>, 3> kColours = {kTallColour, kMiddleColour,
                                                                      kLowColour};
    materials[kind] = b.AddMaterial(kNames[kind], kColours[kind]);
  }
  tinygltf::Node node;
  node.name = o.name;
  node.mesh = b.AddMesh(o.name, mesh, materials[kind]);
  node.translation = {o.center.x(), 0.0, o.center.y()};
  // A yaw turns +X toward -Z (core/vec.h), which is exactly a right-handed rotation about +Y: the
  // node rotation is the yaw as an axis-angle quaternion (x, y, z, w).
  if (box && o.yaw != 0.0) node.rotation = {0.0, std::sin(0.5 * o.yaw), 0.0, std::cos(0.5 * o.yaw)};
  b.AddNode(std::move(node), /*at_root=*/true);
}

// Adds a clip's channels to the model's one animation: one shared time accessor; the root's
// translation; every joint's rotation. The skeleton's n joints are nodes from `first_joint` on.
void AddActorAnimation(const animation::Clip& clip, std::size_t n, int first_joint,
                       GlbBuilder& b) {
  const std::size_t frames = clip.frames.size();
  std::vector<float> times(frames);
  for (std::size_t f = 0; f < frames; ++f) times[f] = F(static_cast<double>(f) / clip.fps);
  tinygltf::Animation& anim = b.model().animations.at(0);
  const int input = b.AddFloats(times, TINYGLTF_TYPE_SCALAR, 1, 0, /*with_bounds=*/true);
  const auto add_channel = [&](const std::vector<float>& values, int type, int components, int node,
                               const char* path) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = b.AddFloats(values, type, components, 0, false);
    sampler.interpolation = "LINEAR";
    anim.samplers.push_back(std::move(sampler));
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(anim.samplers.size()) - 1;
    channel.target_node = node;
    channel.target_path = path;
    anim.channels.push_back(std::move(channel));
  };
  std::vector<float> values;
  values.reserve(3 * frames);
  for (const animation::Pose& pose : clip.frames) {
    for (int k = 0; k < 3; ++k) values.push_back(F(pose.root_position[k]));
  }
  add_channel(values, TINYGLTF_TYPE_VEC3, 3, first_joint, "translation");
  for (std::size_t j = 0; j < n; ++j) {
    values.clear();
    Eigen::Vector4d previous = Eigen::Vector4d::Zero();
    for (const animation::Pose& pose : clip.frames) {
      // Unit length, and on the same side of the 4-sphere as the previous key: q and -q are the
      // same rotation, but an interpolating reader would otherwise swing the long way round.
      Eigen::Vector4d q = pose.rotations[j].coeffs().normalized();  // (x, y, z, w)
      if (q.dot(previous) < 0.0) q = -q;
      previous = q;
      for (int k = 0; k < 4; ++k) values.push_back(F(q[k]));
    }
    add_channel(values, TINYGLTF_TYPE_VEC4, 4, first_joint + static_cast<int>(j), "rotation");
  }
}

// Adds the actor's nodes, skin and body, and its channels to the model's one animation.
void AddActor(const GltfActor& actor, int material, GlbBuilder& b) {
  const auto& joints = actor.skeleton.joints;
  const std::size_t n = joints.size();
  const std::vector<Vec3> rest = RestPositions(actor.skeleton);

  // The armature: a plain group node named after the actor, holding the root joint. Importers
  // (Blender) make it the armature object, so the actor's name is what a user sees.
  tinygltf::Node armature;
  armature.name = actor.name;
  const int armature_node = b.AddNode(std::move(armature), /*at_root=*/true);
  const int first_joint = static_cast<int>(b.model().nodes.size());
  for (std::size_t j = 0; j < n; ++j) {
    tinygltf::Node node;
    node.name = joints[j].name;
    node.translation = {joints[j].offset.x(), joints[j].offset.y(), joints[j].offset.z()};
    const int index = b.AddNode(std::move(node), false);
    const int parent = joints[j].parent < 0 ? armature_node : first_joint + joints[j].parent;
    b.model().nodes[parent].children.push_back(index);
  }

  // Inverse bind matrices: the rest pose has no rotations, so each is a translation by minus the
  // joint's rest position (column-major 4x4).
  std::vector<float> ibm;
  ibm.reserve(16 * n);
  for (std::size_t j = 0; j < n; ++j) {
    const std::array<float, 16> m = {
        1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, F(-rest[j].x()), F(-rest[j].y()), F(-rest[j].z()), 1};
    ibm.insert(ibm.end(), m.begin(), m.end());
  }
  tinygltf::Skin skin;
  skin.name = actor.name;
  skin.inverseBindMatrices = b.AddFloats(ibm, TINYGLTF_TYPE_MAT4, 16, 0, false);
  skin.skeleton = first_joint;
  for (std::size_t j = 0; j < n; ++j) skin.joints.push_back(first_joint + static_cast<int>(j));
  b.model().skins.push_back(std::move(skin));

  // The body: its own node at the scene root without a transform (glTF ignores a skinned mesh
  // node's transform, and the validator flags one).
  tinygltf::Node body;
  body.name = actor.name + "_body";
  body.mesh = b.AddMesh(body.name, BodyMesh(actor.skeleton, rest), material);
  body.skin = static_cast<int>(b.model().skins.size()) - 1;
  b.AddNode(std::move(body), /*at_root=*/true);

  AddActorAnimation(actor.clip, n, first_joint, b);
}

}  // namespace

Result<std::vector<std::uint8_t>> WriteGlb(const world::World& world,
                                           std::span<const GltfActor> actors) {
  std::vector<Error> errors;
  for (std::size_t a = 0; a < actors.size(); ++a) CheckActor(actors[a], a, errors);
  if (!errors.empty()) return errors;

  GlbBuilder b;
  std::array<int, 3> obstacle_materials = {-1, -1, -1};
  for (const world::Obstacle& o : world.obstacles()) AddObstacle(o, obstacle_materials, b);
  if (!actors.empty()) {
    const int actor_material = b.AddMaterial("actor", kActorColour);
    // One animation for all actors, not one each: importers play one animation at a time (Blender
    // makes only the first active and stashes the others, muted), and the run is one performance.
    b.model().animations.emplace_back().name = kAnimationName;
    for (const GltfActor& actor : actors) AddActor(actor, actor_material, b);
  }
  return b.Finish();
}

}  // namespace tauwalk::io
