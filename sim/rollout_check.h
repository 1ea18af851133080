#pragma once
// Detection of rollouts that exploded or tunnelled, so their future can be resampled.
#include <array>
#include <string>

#include "scenes/trajectory.h"
#include "sim/engine.h"

namespace ft::sim {

struct RolloutLimits {
  double max_speed = 50.0;       // m/s, between consecutive frames
  double min_height = -0.05;     // m: a centre of mass below this went through the floor
  double max_penetration = 0.1;  // m, deepest contact reported by the engine
};

enum class RolloutFault { kNone = 0, kNonFinite, kBelowFloor, kTooFast, kDeepPenetration };
inline constexpr int kRolloutFaultCount = 5;

// "none", "non_finite", "below_floor", "too_fast", "deep_penetration".
const char* RolloutFaultName(RolloutFault fault);

// The first fault found in a rollout, or kNone. `fps` converts frame displacements to speed.
RolloutFault CheckRollout(const scenes::Trajectory& trajectory,
                          const RolloutDiagnostics& diagnostics, const RolloutLimits& limits,
                          double fps);

}  // namespace ft::sim
