#pragma once
// The Open Dynamics Engine backend of ft::sim::Engine (libode, double precision).
//
// Each Simulate() call builds a fresh dWorld with one body per object and exact primitive
// geoms (dBox, dCylinder along local z, dSphere) plus the plane z = 0, steps it with the
// direct (Dantzig LCP) solver dWorldStep, and destroys it again. dWorldStep rather than
// dWorldQuickStep: it is exact for the few dozen contacts of a scene, fast enough (hundreds
// of 24-frame rollouts per second per core), and QuickStep reorders constraints with ODE's
// global random generator, which would break determinism across runs and threads.
// Box-cylinder pairs fall back to a faceted cylinder mesh where ODE's native collider misses
// a contact (see CollidePair in ode_engine.cc). ODE headers stay inside ode_engine.cc.
//
// Threads: the library is initialised once per process (dInitODE2) and each calling thread
// gets its own ODE thread data (dAllocateODEDataForThread) on first use, so separate
// OdeEngine objects may simulate concurrently on separate threads.
#include <string>

#include "sim/engine.h"

namespace ft::sim::ode {

class OdeEngine : public Engine {
 public:
  OdeEngine() = default;

  // "ode".
  std::string name() const override;
  // The linked library, e.g. "ODE 0.16.2".
  std::string version() const override;

 private:
  void DoSimulate(const scenes::SceneSpec& scene, const scenes::InitialVelocities& velocities,
                  scenes::Trajectory* out, RolloutDiagnostics* diagnostics,
                  ContactLog* contacts) override;
};

}  // namespace ft::sim::ode
