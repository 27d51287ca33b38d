// Typed ids: an ObstacleId cannot be passed where an ActorId is expected. An id is an index in scene
// order: an ObstacleId indexes SceneDesc::obstacles and world::World::obstacles(), an ActorId
// SceneDesc::actors, the actors of a sim::Crowd (the index Crowd::state and Crowd::record take) and
// record::RunRecord::actors (ActorRecord::id).
// Default-constructed ids are invalid.
#pragma once

#include <cstdint>
#include <limits>

namespace tauwalk {

template <typename Tag>
class Id {
 public:
  static constexpr std::uint32_t kInvalidIndex = std::numeric_limits<std::uint32_t>::max();

  constexpr Id() = default;
  constexpr explicit Id(std::uint32_t index) : index_(index) {}

  constexpr std::uint32_t index() const { return index_; }
  constexpr bool valid() const { return index_ != kInvalidIndex; }
  constexpr explicit operator bool() const { return valid(); }
  friend constexpr auto operator<=>(const Id&, const Id&) = default;

 private:
  std::uint32_t index_ = kInvalidIndex;
};

struct ObstacleTag {};
struct ActorTag {};
using ObstacleId = Id<ObstacleTag>;
using ActorId = Id<ActorTag>;

}  // namespace tauwalk
