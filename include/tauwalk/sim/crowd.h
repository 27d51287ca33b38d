// A crowd stepped by its owner, one fixed step at a time: what a game or crowd engine embeds.
// sim::Simulate is Create, Step until all are done, TakeRecord.
//
//   tauwalk::world::World world(scene);
//   auto crowd = tauwalk::sim::Crowd::Create(scene, world, config);   // routes planned here
//   while (!crowd->all_done()) crowd->Step();                          // no allocation per step
//   tauwalk::record::RunRecord record = crowd->TakeRecord();
#pragma once

#include <cstddef>
#include <memory>

#include "tauwalk/core/result.h"
#include "tauwalk/scene/scene_desc.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/sim/sim_config.h"
#include "tauwalk/world/world.h"

namespace tauwalk::sim {

// Where an actor is at the crowd's present time.
struct ActorState {
  Vec2 position = Vec2::Zero();  // The pelvis over the ground. [m] [world]
  Vec2 velocity = Vec2::Zero();  // [m/s]
  bool done = false;             // Arrived, blocked or out of time.
};

class Crowd {
 public:
  // Builds the navigation mesh (when there are planned obstacles) and every actor's route.
  // `scene` (validated, as for Simulate) and `world` (built from it) are only referenced, and
  // must outlive the crowd; `config` is copied. Fails on a configuration or body it cannot
  // simulate.
  static Result<Crowd> Create(const scene::SceneDesc& scene, const world::World& world,
                              const SimConfig& config);

  Crowd(Crowd&&) noexcept;
  Crowd& operator=(Crowd&&) noexcept;
  ~Crowd();

  // Every actor from time_s() to time_s() + dt_s: all see the others as they were at time_s(),
  // then each advances, on config.threads threads.
  void Step();

  double time_s() const;
  std::size_t size() const;
  std::size_t done_count() const;
  bool all_done() const { return done_count() == size(); }
  ActorState state(ActorId actor) const;
  // What the actor has done so far: its footsteps up to the one under way (planned when it
  // lifted), root keys, decisions and crossings -- all of them, or the last with a bounded history
  // (SimConfig::history_steps). Valid until the next Step.
  const record::ActorRecord& record(ActorId actor) const;

  // The record of every actor up to now (an actor still walking ends where the last step began);
  // call once, last.
  record::RunRecord TakeRecord();

 private:
  struct Impl;
  explicit Crowd(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace tauwalk::sim
