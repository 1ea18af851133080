#include "sim/rollout_check.h"

#include <cmath>

#include "core/error.h"

namespace ft::sim {

const char* RolloutFaultName(RolloutFault fault) {
  switch (fault) {
    case RolloutFault::kNone:
      return "none";
    case RolloutFault::kNonFinite:
      return "non_finite";
    case RolloutFault::kBelowFloor:
      return "below_floor";
    case RolloutFault::kTooFast:
      return "too_fast";
    case RolloutFault::kDeepPenetration:
      return "deep_penetration";
  }
  FT_CHECK(false);
}

RolloutFault CheckRollout(const scenes::Trajectory& trajectory,
                          const RolloutDiagnostics& diagnostics, const RolloutLimits& limits,
                          double fps) {
  for (double v : trajectory.data()) {
    if (!std::isfinite(v)) return RolloutFault::kNonFinite;
  }
  for (int t = 0; t < trajectory.frames(); ++t) {
    for (int i = 0; i < trajectory.objects(); ++i) {
      const Eigen::Vector3d p = trajectory.Position(t, i);
      if (p.z() < limits.min_height) return RolloutFault::kBelowFloor;
      if (t > 0 && (p - trajectory.Position(t - 1, i)).norm() * fps > limits.max_speed) {
        return RolloutFault::kTooFast;
      }
    }
  }
  if (!(diagnostics.max_penetration <= limits.max_penetration)) {
    return RolloutFault::kDeepPenetration;
  }
  return RolloutFault::kNone;
}

}  // namespace ft::sim
