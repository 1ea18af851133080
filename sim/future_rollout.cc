#include "sim/future_rollout.h"

#include "core/error.h"
#include "core/rng.h"
#include "scenes/scene_sampler.h"

namespace ft::sim {

FutureRollout RollOutFuture(Engine& engine, const scenes::SceneSpec& scene, int future_index,
                            const RolloutLimits& limits, int max_attempts,
                            std::uint64_t stream_offset, bool record_events) {
  FutureRollout result;
  for (int attempt = 0; attempt < max_attempts; ++attempt) {
    const std::uint64_t seed =
        FutureSeed(scene.seed, static_cast<std::uint64_t>(future_index) + stream_offset,
                   static_cast<std::uint64_t>(attempt));
    scenes::InitialVelocities v = scenes::SampleVelocities(scene, seed);
    RolloutDiagnostics diag;
    ContactLog contacts;
    scenes::Trajectory traj = engine.Simulate(scene, v, &diag, record_events ? &contacts : nullptr);
    const RolloutFault fault = CheckRollout(traj, diag, limits, scene.timing.fps);
    if (fault == RolloutFault::kNone) {
      result.trajectory = std::move(traj);
      result.velocities = std::move(v);
      result.seed = seed;
      result.attempt = attempt;
      if (record_events) result.events = contacts.events();
      return result;
    }
    ++result.rejections[static_cast<int>(fault)];
  }
  throw Error("sim::RollOutFuture(): scene seed " + std::to_string(scene.seed) + " future " +
              std::to_string(future_index) + ": every one of " + std::to_string(max_attempts) +
              " attempts was rejected on engine " + engine.name());
}

}  // namespace ft::sim
