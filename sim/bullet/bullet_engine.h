#pragma once
// The Bullet backend (Debian's float64 build of Bullet 3): btDiscreteDynamicsWorld with the
// sequential-impulse solver. Bullet headers stay inside bullet_engine.cc.
#include <memory>
#include <string>

#include "sim/engine.h"

namespace ft::sim::bullet {

class BulletEngine final : public Engine {
 public:
  BulletEngine();
  ~BulletEngine() override;
  std::string name() const override { return "bullet"; }
  std::string version() const override;

 private:
  // The support trees of the mesh shapes' hulls (sim/bullet/hull_shape.h), built once per
  // mesh shape and scale and kept for later rollouts.
  struct HullCache;
  std::unique_ptr<HullCache> hulls_;

  void DoSimulate(const scenes::SceneSpec& scene, const scenes::InitialVelocities& velocities,
                  scenes::Trajectory* out, RolloutDiagnostics* diagnostics,
                  ContactLog* contacts) override;
};

}  // namespace ft::sim::bullet
