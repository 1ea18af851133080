#include "sim/engine_registry.h"

#include "core/config.h"
#if FT_WITH_BULLET
#include "sim/bullet/bullet_engine.h"
#endif
#if FT_WITH_ODE
#include "sim/ode/ode_engine.h"
#endif

namespace ft::sim {

const Registry<EngineFactory>& Engines() {
  static const Registry<EngineFactory> kEngines("engine", {
#if FT_WITH_BULLET
    {"bullet",
     "Bullet "
     "(btDiscreteDynamicsWorld, float64)",
     [] { return std::unique_ptr<Engine>(new bullet::BulletEngine()); }},
#endif
#if FT_WITH_ODE
        {"ode", "Open Dynamics Engine (dWorldStep, double)",
         [] { return std::unique_ptr<Engine>(new ode::OdeEngine()); }},
#endif
  });
  return kEngines;
}

std::unique_ptr<Engine> MakeEngine(const std::string& name) {
  return Engines().Find(name).factory();
}

}  // namespace ft::sim
