#pragma once
// The engine-independent physics interface. A backend (sim/bullet, sim/ode) turns a scene's
// initial state plus one future's initial velocities into a scenes::Trajectory.
//
// Contract every backend honours (checked by tests/sim/conformance_test.cc):
// - World z up, gravity scene.gravity; the floor is the static plane z = 0.
// - Exact primitive collision shapes: box (cube), cylinder with its axis along local z,
//   sphere; sizes from scenes/shape.h at the object's scale; mass from the spec, inertia
//   scenes::PrincipalInertia.
// - Contact friction and restitution of two bodies combine by product.
// - Fixed steps of scene.timing.StepSeconds() (1/240 s), scene.timing.substeps per frame;
//   frame 0 is recorded before any step; angular velocities start at zero.
// - Deterministic: the same inputs give bit-identical output on every run and thread.
// - A fresh world per call; an Engine may be used from one thread at a time, and separate
//   Engine objects from separate threads concurrently.
#include <memory>
#include <string>

#include "scenes/scene_spec.h"
#include "scenes/trajectory.h"
#include "sim/contact_events.h"

namespace ft::sim {

// What a backend observed during a rollout, for rejection checks.
struct RolloutDiagnostics {
  double max_penetration = 0.0;  // deepest contact penetration seen at any step (m, >= 0)
};

class Engine {
 public:
  virtual ~Engine() = default;
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // Rolls out `scene` from its initial placement with initial linear velocities `velocities`
  // (one per object, m/s). Returns scene.timing.frames poses per object.
  // Throws ft::InputError if velocities.size() != scene.objects.size() or timing is invalid.
  // With `contacts`, the engine's contact points of every step go into it (Begin() and
  // Finish() are called here), for the rollout's collision events; recording them never
  // changes the trajectory.
  scenes::Trajectory Simulate(const scenes::SceneSpec& scene,
                              const scenes::InitialVelocities& velocities,
                              RolloutDiagnostics* diagnostics = nullptr,
                              ContactLog* contacts = nullptr);

  // Registry name ("bullet", "ode") and the linked library's version string.
  virtual std::string name() const = 0;
  virtual std::string version() const = 0;

 protected:
  Engine() = default;

 private:
  // Backend hook: `out` is already sized (frames x objects); fill every frame. When
  // `contacts` is not null, report each step's contact points (ContactLog::RecordStep).
  virtual void DoSimulate(const scenes::SceneSpec& scene,
                          const scenes::InitialVelocities& velocities, scenes::Trajectory* out,
                          RolloutDiagnostics* diagnostics, ContactLog* contacts) = 0;
};

}  // namespace ft::sim
