// The glb writer, read back with tinygltf: structure (names, skins, animations), the validator's
// demands, and geometry where the world says it is.
#include "tauwalk/io/gltf.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "consumers/export_fixtures.h"
#include "tauwalk/world/obstacle.h"

namespace tauwalk::io {
namespace {

using test_support::HandBuiltActor;
using test_support::KerbsideScene;

constexpr double kFloatTolerance = 1e-5;  // float32 storage of metre-scale values [m]

struct Loaded {
  bool ok = false;
  std::string error;
  tinygltf::Model model;
};

Loaded Load(const std::vector<std::uint8_t>& bytes) {
  Loaded out;
  tinygltf::TinyGLTF loader;
  std::string warn;
  out.ok = loader.LoadBinaryFromMemory(&out.model, &out.error, &warn, bytes.data(),
                                       static_cast<unsigned int>(bytes.size()));
  return out;
}

// An accessor's floats, tightly packed (our writer never interleaves).
std::vector<float> ReadFloats(const tinygltf::Model& m, int accessor_index) {
  const tinygltf::Accessor& a = m.accessors.at(accessor_index);
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const tinygltf::BufferView& v = m.bufferViews.at(a.bufferView);
  const std::size_t n = a.count * tinygltf::GetNumComponentsInType(a.type);
  std::vector<float> out(n);
  std::memcpy(out.data(), m.buffers.at(v.buffer).data.data() + v.byteOffset + a.byteOffset,
              n * sizeof(float));
  return out;
}

int FindNode(const tinygltf::Model& m, const std::string& name) {
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    if (m.nodes[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

class GltfTest : public ::testing::Test {
 protected:
  GltfTest() : world_(KerbsideScene()) {
    actors_.push_back(HandBuiltActor("walker", 40, 30.0, {0, 0}));
    actors_.push_back(HandBuiltActor("jogger", 25, 50.0, {2, -3}));
  }

  tinygltf::Model Write() {
    auto bytes = WriteGlb(world_, actors_);
    EXPECT_TRUE(bytes.ok()) << (bytes.ok() ? "" : bytes.errors()[0].ToString());
    if (!bytes.ok()) return {};
    Loaded loaded = Load(bytes.value());
    EXPECT_TRUE(loaded.ok) << loaded.error;
    return std::move(loaded.model);
  }

  world::World world_;
  std::vector<GltfActor> actors_;
};

TEST_F(GltfTest, NamesEveryObstacleNodeAndPutsThemAtTheSceneRoot) {
  const tinygltf::Model m = Write();
  ASSERT_EQ(m.scenes.size(), 1u);
  const std::set<int> roots(m.scenes[0].nodes.begin(), m.scenes[0].nodes.end());
  for (const world::Obstacle& o : world_.obstacles()) {
    const int node = FindNode(m, o.name);
    ASSERT_GE(node, 0) << o.name;
    EXPECT_TRUE(roots.count(node)) << o.name;
    EXPECT_GE(m.nodes[node].mesh, 0) << o.name;
  }
}

TEST_F(GltfTest, SkinJointsMirrorTheSkeleton) {
  const tinygltf::Model m = Write();
  ASSERT_EQ(m.skins.size(), actors_.size());
  for (std::size_t a = 0; a < actors_.size(); ++a) {
    const auto& joints = actors_[a].skeleton.joints;
    const tinygltf::Skin& skin = m.skins[a];
    ASSERT_EQ(skin.joints.size(), joints.size());
    // Parent of each joint node, from the children lists.
    std::map<int, int> parent_of;
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
      for (int c : m.nodes[i].children) parent_of[c] = static_cast<int>(i);
    }
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const tinygltf::Node& node = m.nodes.at(skin.joints[j]);
      EXPECT_EQ(node.name, joints[j].name);
      ASSERT_EQ(node.translation.size(), 3u);
      EXPECT_NEAR(node.translation[1], joints[j].offset.y(), 1e-12);
      if (joints[j].parent >= 0) {
        EXPECT_EQ(parent_of.at(skin.joints[j]), skin.joints[joints[j].parent]) << joints[j].name;
      } else {
        // The root joint hangs under the armature node named after the actor.
        EXPECT_EQ(m.nodes.at(parent_of.at(skin.joints[j])).name, actors_[a].name);
      }
    }
    // Inverse bind matrices undo each joint's rest position.
    const std::vector<float> ibm = ReadFloats(m, skin.inverseBindMatrices);
    ASSERT_EQ(ibm.size(), 16 * joints.size());
    const double hips_height = joints[0].offset.y();
    EXPECT_NEAR(ibm[13], -hips_height, kFloatTolerance);
  }
}

TEST_F(GltfTest, SkinnedBodyNodeIsAtTheRootWithoutTransform) {
  const tinygltf::Model m = Write();
  const std::set<int> roots(m.scenes[0].nodes.begin(), m.scenes[0].nodes.end());
  for (std::size_t a = 0; a < actors_.size(); ++a) {
    const int body = FindNode(m, actors_[a].name + "_body");
    ASSERT_GE(body, 0);
    const tinygltf::Node& node = m.nodes[body];
    EXPECT_TRUE(roots.count(body));
    EXPECT_EQ(node.skin, static_cast<int>(a));
    EXPECT_GE(node.mesh, 0);
    EXPECT_TRUE(node.translation.empty() && node.rotation.empty() && node.scale.empty() &&
                node.matrix.empty());
    // Every vertex is wholly weighted to a joint of the skin.
    const tinygltf::Primitive& p = m.meshes[node.mesh].primitives.at(0);
    const std::vector<float> weights = ReadFloats(m, p.attributes.at("WEIGHTS_0"));
    ASSERT_FALSE(weights.empty());
    for (std::size_t v = 0; v < weights.size(); v += 4) {
      EXPECT_FLOAT_EQ(weights[v] + weights[v + 1] + weights[v + 2] + weights[v + 3], 1.0f);
    }
    EXPECT_EQ(m.accessors[p.attributes.at("JOINTS_0")].componentType,
              TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  }
}

TEST_F(GltfTest, OneAnimationWithEveryActorsRootTranslationAndJointRotations) {
  const tinygltf::Model m = Write();
  ASSERT_EQ(m.animations.size(), 1u);
  const tinygltf::Animation& anim = m.animations[0];
  EXPECT_EQ(anim.name, kAnimationName);
  std::size_t channels = 0;
  for (const GltfActor& actor : actors_) channels += actor.skeleton.joints.size() + 1;
  ASSERT_EQ(anim.samplers.size(), channels);
  ASSERT_EQ(anim.channels.size(), channels);
  for (std::size_t a = 0; a < actors_.size(); ++a) {
    const GltfActor& actor = actors_[a];
    const std::vector<int>& joint_nodes = m.skins[a].joints;
    const std::set<int> nodes(joint_nodes.begin(), joint_nodes.end());
    int translations = 0, rotations = 0;
    for (const tinygltf::AnimationChannel& c : anim.channels) {
      if (!nodes.count(c.target_node)) continue;  // another actor's
      const tinygltf::AnimationSampler& s = anim.samplers.at(c.sampler);
      EXPECT_EQ(s.interpolation, "LINEAR");
      const tinygltf::Accessor& input = m.accessors.at(s.input);
      EXPECT_EQ(input.count, actor.clip.frames.size());
      ASSERT_EQ(input.minValues.size(), 1u);
      ASSERT_EQ(input.maxValues.size(), 1u);
      EXPECT_EQ(input.minValues[0], 0.0);
      EXPECT_NEAR(input.maxValues[0],
                  static_cast<double>(actor.clip.frames.size() - 1) / actor.clip.fps, 1e-6);
      EXPECT_EQ(m.accessors.at(s.output).count, actor.clip.frames.size());
      if (c.target_path == "translation") {
        ++translations;
        EXPECT_EQ(c.target_node, joint_nodes[0]);
        const std::vector<float> values = ReadFloats(m, s.output);
        const Vec3& last = actor.clip.frames.back().root_position;
        EXPECT_NEAR(values[values.size() - 1], last.z(), kFloatTolerance);
      } else {
        EXPECT_EQ(c.target_path, "rotation");
        ++rotations;
      }
    }
    EXPECT_EQ(translations, 1) << actor.name;
    EXPECT_EQ(rotations, static_cast<int>(actor.skeleton.joints.size())) << actor.name;
  }
}

TEST_F(GltfTest, PositionAndAnimationInputAccessorsHaveBoundsThatMatchTheData) {
  const tinygltf::Model m = Write();
  std::set<int> needs_bounds;
  for (const tinygltf::Mesh& mesh : m.meshes) {
    for (const tinygltf::Primitive& p : mesh.primitives)
      needs_bounds.insert(p.attributes.at("POSITION"));
  }
  for (const tinygltf::Animation& anim : m.animations) {
    for (const tinygltf::AnimationSampler& s : anim.samplers) needs_bounds.insert(s.input);
  }
  ASSERT_FALSE(needs_bounds.empty());
  for (int i : needs_bounds) {
    const tinygltf::Accessor& a = m.accessors[i];
    const int components = tinygltf::GetNumComponentsInType(a.type);
    ASSERT_EQ(a.minValues.size(), static_cast<std::size_t>(components)) << "accessor " << i;
    ASSERT_EQ(a.maxValues.size(), static_cast<std::size_t>(components)) << "accessor " << i;
    const std::vector<float> values = ReadFloats(m, i);
    for (int k = 0; k < components; ++k) {
      float lo = values[k], hi = values[k];
      for (std::size_t v = k; v < values.size(); v += components) {
        lo = std::min(lo, values[v]);
        hi = std::max(hi, values[v]);
      }
      // Exactly: the validator compares the bounds with the stored floats.
      EXPECT_EQ(static_cast<float>(a.minValues[k]), lo);
      EXPECT_EQ(static_cast<float>(a.maxValues[k]), hi);
    }
  }
}

TEST_F(GltfTest, BufferViewsAreAlignedAndAnimationViewsHaveNoTarget) {
  const tinygltf::Model m = Write();
  for (const tinygltf::BufferView& v : m.bufferViews) EXPECT_EQ(v.byteOffset % 4, 0u);
  std::set<int> untargeted;
  for (const tinygltf::Skin& s : m.skins)
    untargeted.insert(m.accessors[s.inverseBindMatrices].bufferView);
  for (const tinygltf::Animation& anim : m.animations) {
    for (const tinygltf::AnimationSampler& s : anim.samplers) {
      untargeted.insert(m.accessors[s.input].bufferView);
      untargeted.insert(m.accessors[s.output].bufferView);
    }
  }
  for (int v : untargeted) EXPECT_EQ(m.bufferViews[v].target, 0) << "buffer view " << v;
}

TEST_F(GltfTest, RotationKeysAreUnitAndSignContinuous) {
  // Feed a frame whose quaternions are not normalised and flip sign between frames: the same
  // rotations, which must come out unit length and in one hemisphere.
  for (std::size_t f = 0; f < actors_[0].clip.frames.size(); ++f) {
    for (animation::Quat& q : actors_[0].clip.frames[f].rotations) {
      q.coeffs() *= (f % 2 == 0) ? 3.0 : -0.5;
    }
  }
  const tinygltf::Model m = Write();
  int checked = 0;
  for (const tinygltf::Animation& anim : m.animations) {
    for (const tinygltf::AnimationChannel& c : anim.channels) {
      if (c.target_path != "rotation") continue;
      const std::vector<float> q = ReadFloats(m, anim.samplers[c.sampler].output);
      for (std::size_t i = 0; i < q.size(); i += 4) {
        const double norm = std::sqrt(double(q[i]) * q[i] + double(q[i + 1]) * q[i + 1] +
                                      double(q[i + 2]) * q[i + 2] + double(q[i + 3]) * q[i + 3]);
        EXPECT_NEAR(norm, 1.0, 1e-6);
        if (i >= 4) {
          const double dot =
              q[i] * q[i - 4] + q[i + 1] * q[i - 3] + q[i + 2] * q[i - 2] + q[i + 3] * q[i - 1];
          EXPECT_GE(dot, 0.0);
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 0);
}

// Applies a node's translation and rotation (no scale in our files) to a point.
Vec3 NodeToWorld(const tinygltf::Node& node, const Vec3& p) {
  Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
  if (node.rotation.size() == 4) {
    r = Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
  }
  Vec3 t = Vec3::Zero();
  if (node.translation.size() == 3)
    t = {node.translation[0], node.translation[1], node.translation[2]};
  return t + r * p;
}

TEST_F(GltfTest, ObstacleVerticesLieOnTheirYawedFootprints) {
  const tinygltf::Model m = Write();
  for (const world::Obstacle& o : world_.obstacles()) {
    const tinygltf::Node& node = m.nodes.at(FindNode(m, o.name));
    const tinygltf::Primitive& p = m.meshes.at(node.mesh).primitives.at(0);
    const std::vector<float> pos = ReadFloats(m, p.attributes.at("POSITION"));
    std::vector<Vec2> ground;
    for (std::size_t i = 0; i < pos.size(); i += 3) {
      const Vec3 w = NodeToWorld(node, Vec3(pos[i], pos[i + 1], pos[i + 2]));
      EXPECT_GE(w.y(), -kFloatTolerance);
      EXPECT_LE(w.y(), o.height + kFloatTolerance);
      // On the footprint's closed set (grown by float rounding) ...
      EXPECT_TRUE(world::Contains(o, {w.x(), w.z()}, kFloatTolerance))
          << o.name << " " << w.transpose();
      ground.push_back({w.x(), w.z()});
    }
    // ... and reaching its edge: for a box, each yawed corner is a vertex.
    if (o.shape == scene::Shape::kBox) {
      for (const double sx : {-1.0, 1.0}) {
        for (const double sz : {-1.0, 1.0}) {
          const Vec2 corner =
              o.center + RotateByYaw({sx * o.half_extents.x(), sz * o.half_extents.y()}, o.yaw);
          EXPECT_FALSE(world::Contains(o, corner + (corner - o.center) * 1e-3)) << o.name;
          double nearest = 1e9;
          for (const Vec2& g : ground) nearest = std::min(nearest, (g - corner).norm());
          EXPECT_LT(nearest, kFloatTolerance) << o.name << " corner " << corner.transpose();
        }
      }
    } else {
      double farthest = 0.0;
      for (const Vec2& g : ground) farthest = std::max(farthest, (g - o.center).norm());
      EXPECT_NEAR(farthest, o.radius, kFloatTolerance) << o.name;
    }
  }
}

// Engines cull back faces: every triangle must wind counter-clockwise seen from outside, which is
// the side its vertex normals point to.
TEST_F(GltfTest, TrianglesFaceTheirNormals) {
  const tinygltf::Model m = Write();
  int triangles = 0;
  for (const tinygltf::Mesh& mesh : m.meshes) {
    const tinygltf::Primitive& p = mesh.primitives.at(0);
    const std::vector<float> pos = ReadFloats(m, p.attributes.at("POSITION"));
    const std::vector<float> nor = ReadFloats(m, p.attributes.at("NORMAL"));
    const tinygltf::Accessor& a = m.accessors.at(p.indices);
    ASSERT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    const tinygltf::BufferView& v = m.bufferViews.at(a.bufferView);
    std::vector<std::uint16_t> idx(a.count);
    std::memcpy(idx.data(), m.buffers[0].data.data() + v.byteOffset + a.byteOffset,
                a.count * sizeof(std::uint16_t));
    const auto at = [](const std::vector<float>& f, int i) {
      return Vec3(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
    };
    for (std::size_t t = 0; t < idx.size(); t += 3) {
      const Vec3 pa = at(pos, idx[t]), pb = at(pos, idx[t + 1]), pc = at(pos, idx[t + 2]);
      const Vec3 n = at(nor, idx[t]) + at(nor, idx[t + 1]) + at(nor, idx[t + 2]);
      EXPECT_GT((pb - pa).cross(pc - pa).dot(n), 0.0) << mesh.name << " triangle " << t / 3;
      ++triangles;
    }
  }
  EXPECT_GT(triangles, 0);
}

TEST_F(GltfTest, MaterialsFollowTheObstacleKind) {
  const tinygltf::Model m = Write();
  const auto colour_of = [&](const std::string& name) {
    const tinygltf::Node& node = m.nodes.at(FindNode(m, name));
    const int material = m.meshes.at(node.mesh).primitives.at(0).material;
    return m.materials.at(material).pbrMetallicRoughness.baseColorFactor;
  };
  EXPECT_EQ(colour_of("shop"), colour_of("post"));   // tall: grey
  EXPECT_NE(colour_of("shop"), colour_of("crate"));  // 0.9 m: green
  EXPECT_EQ(colour_of("can"), colour_of("rail"));    // low: orange
  EXPECT_NE(colour_of("crate"), colour_of("rail"));
  EXPECT_NE(colour_of("shop"), colour_of("rail"));
}

TEST_F(GltfTest, SameInputSameBytes) {
  auto a = WriteGlb(world_, actors_);
  auto b = WriteGlb(world_, actors_);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.value(), b.value());
  EXPECT_EQ(a.value().size() % 4, 0u);
}

TEST_F(GltfTest, EmptyWorldWithoutActorsStillLoads) {
  const world::World empty{scene::SceneDesc{}};
  auto bytes = WriteGlb(empty, {});
  ASSERT_TRUE(bytes.ok());
  EXPECT_TRUE(Load(bytes.value()).ok);
}

TEST_F(GltfTest, LoneJointStillGetsABody) {
  GltfActor lone;
  lone.name = "dot";
  lone.skeleton.joints.push_back({"Hips", -1, Vec3(0, 1, 0), Vec3::Zero(), false});
  lone.clip.frames.push_back({Vec3(0, 1, 0), {animation::Quat::Identity()}});
  auto bytes = WriteGlb(world_, {&lone, 1});
  ASSERT_TRUE(bytes.ok());
  const Loaded loaded = Load(bytes.value());
  ASSERT_TRUE(loaded.ok) << loaded.error;
  const tinygltf::Node& body = loaded.model.nodes.at(FindNode(loaded.model, "dot_body"));
  const int position = loaded.model.meshes.at(body.mesh).primitives.at(0).attributes.at("POSITION");
  EXPECT_EQ(loaded.model.accessors.at(position).count, 24u);
}

TEST_F(GltfTest, RejectsFpsTooHighForFloatTimes) {
  std::vector<GltfActor> bad = {actors_[0]};
  bad[0].clip.fps = 1e300;  // 1 / fps rounds to 0 as a float
  auto result = WriteGlb(world_, bad);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.errors()[0].path, "/actors/0/clip/fps");
}

TEST_F(GltfTest, RejectsBadActorsNamingWhere) {
  std::vector<GltfActor> bad = {actors_[0], actors_[1]};
  bad[0].skeleton.joints[3].parent = 7;  // not an earlier joint
  bad[0].clip.fps = 0.0;
  bad[1].clip.frames[4].rotations.pop_back();  // one rotation short
  bad[1].clip.frames[5].root_position.x() = std::nan("");
  auto result = WriteGlb(world_, bad);
  ASSERT_FALSE(result.ok());
  std::set<std::string> paths;
  for (const Error& e : result.errors()) {
    EXPECT_EQ(e.code, ErrorCode::kInvalidValue);
    paths.insert(e.path);
  }
  EXPECT_TRUE(paths.count("/actors/0/skeleton/joints/3/parent"));
  EXPECT_TRUE(paths.count("/actors/0/clip/fps"));
  EXPECT_TRUE(paths.count("/actors/1/clip/frames/4/rotations"));
  EXPECT_TRUE(paths.count("/actors/1/clip/frames/5/root_position"));

  std::vector<GltfActor> empty = {actors_[0]};
  empty[0].clip.frames.clear();
  empty[0].name.clear();
  auto result2 = WriteGlb(world_, empty);
  ASSERT_FALSE(result2.ok());
  EXPECT_EQ(result2.errors().size(), 2u);
}

}  // namespace
}  // namespace tauwalk::io
