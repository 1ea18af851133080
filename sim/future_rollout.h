#pragma once
// One future of a scene: draw its initial velocities, simulate, check, and on a fault draw
// again from the next attempt's seed. Deterministic in (scene, future index).
#include <array>
#include <cstdint>
#include <vector>

#include "scenes/scene_spec.h"
#include "sim/engine.h"
#include "sim/rollout_check.h"

namespace ft::sim {

struct FutureRollout {
  scenes::Trajectory trajectory;
  scenes::InitialVelocities velocities;
  std::uint64_t seed = 0;                            // the accepted attempt's seed
  int attempt = 0;                                   // number of rejected attempts before it
  std::array<int, kRolloutFaultCount> rejections{};  // per RolloutFault
  std::vector<CollisionEvent> events;                // of the accepted attempt, when recorded
};

// Rolls out future `future_index` of `scene`: attempt a uses
// ft::FutureSeed(scene.seed, future_index + stream_offset, a). Throws ft::Error if
// `max_attempts` attempts all fail. `stream_offset` separates independent sets of futures of
// the same scene (e.g. an oracle's draws from the ground truth's). `record_events` fills
// `events` (sim/contact_events.h) without changing anything else.
FutureRollout RollOutFuture(Engine& engine, const scenes::SceneSpec& scene, int future_index,
                            const RolloutLimits& limits = {}, int max_attempts = 100,
                            std::uint64_t stream_offset = 0, bool record_events = false);

}  // namespace ft::sim
