#pragma once
// The Bullet backend (Debian's float64 build of Bullet 3): btDiscreteDynamicsWorld with the
// sequential-impulse solver. Bullet headers stay inside bullet_engine.cc.
#include <string>

#include "sim/engine.h"

namespace ft::sim::bullet {

class BulletEngine final : public Engine {
 public:
  BulletEngine() = default;
  std::string name() const override { return "bullet"; }
  std::string version() const override;

 private:
  void DoSimulate(const scenes::SceneSpec& scene, const scenes::InitialVelocities& velocities,
                  scenes::Trajectory* out, RolloutDiagnostics* diagnostics,
                  ContactLog* contacts) override;
};

}  // namespace ft::sim::bullet
