#pragma once
// Collision events from an engine's own contact information (docs/format.md, events.json).
//
// A backend reports, after each physics step, the contact points its solver used in that
// step (Bullet: the manifold points at or below zero distance; ODE: the contact joints),
// each with the normal impulse the solver applied through it. ContactLog turns that stream
// into events:
// - per step, the points of each pair of instances are summed (impulse) and averaged
//   (position and normal, weighted by impulse; plainly when no impulse was applied);
// - a pair's contact starts at a step where it touches after at least kGapSteps steps without
//   touching (or for the first time); while it keeps touching, with gaps of at most
//   kGapSteps - 1 steps, it is the same contact and is reported once;
// - a contact's impulse is the pair's total normal impulse over its first kImpactSteps steps
//   (the impact; later steps of a lasting contact only carry weight);
// - a contact becomes an event only when that impulse changes the pair's relative velocity by
//   at least kMinDeltaV: impulse * (1 / m_a + 1 / m_b) >= kMinDeltaV (the floor's mass is
//   infinite). This drops resting micro-contacts: a body at rest gains g * dt = 0.042 m/s per
//   step under gravity, 0.125 m/s over the impact window, below the threshold.
#include <Eigen/Core>
#include <array>
#include <map>
#include <vector>

#include "scenes/scene_spec.h"

namespace ft::sim {

// One contact point of one step, as a backend reports it.
struct ContactPoint {
  int instance_a = 0;  // instance ids, 0 = the floor; instance_a < instance_b
  int instance_b = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world, m
  // unit, world: the direction of the impulse on instance_b (minus it acts on instance_a);
  // +z for a contact with the floor
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double impulse = 0.0;  // normal impulse applied in the step, N s, >= 0
};

struct CollisionEvent {
  int step = 0;     // index of the physics step whose contacts started it (0-based)
  double time = 0;  // s: step * dt, the time of the state in which the contact was found
  int frame = 0;    // the first frame recorded after that step: step / substeps + 1
  std::array<int, 2> instances{};                      // ascending, 0 = the floor
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world, m, at the first step
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // unit, the impulse on instances[1]
  double impulse = 0.0;                                // N s, over the impact window
};

class ContactLog {
 public:
  static constexpr int kGapSteps = 5;         // 1/48 s at 240 steps/s
  static constexpr int kImpactSteps = 3;      // 1/80 s
  static constexpr double kMinDeltaV = 0.25;  // m/s

  // Starts a log for one rollout of `scene` (masses, timing); clears earlier events.
  void Begin(const scenes::SceneSpec& scene);
  // The contact points of physics step `step` (steps are reported in increasing order; a
  // step without contacts need not be reported).
  void RecordStep(int step, const std::vector<ContactPoint>& points);
  // Closes the contacts still open; the events are then complete.
  void Finish();

  // The events, ordered by step, then by instances.
  const std::vector<CollisionEvent>& events() const { return events_; }

 private:
  struct Open {
    CollisionEvent event;
    int last_step = 0;    // last step in which the pair touched
    bool closed = false;  // its impact window is over (the event was decided)
  };
  void Decide(Open* open);

  std::vector<double> inverse_masses_;  // by instance id; 0 for the floor
  double dt_ = 0.0;
  int substeps_ = 1;
  std::map<std::pair<int, int>, Open> open_;
  std::vector<CollisionEvent> events_;
};

}  // namespace ft::sim
