#include "sim/engine.h"

#include "core/error.h"
#include "scenes/scene_json.h"

namespace ft::sim {

scenes::Trajectory Engine::Simulate(const scenes::SceneSpec& scene,
                                    const scenes::InitialVelocities& velocities,
                                    RolloutDiagnostics* diagnostics, ContactLog* contacts) {
  if (velocities.size() != scene.objects.size()) {
    throw InputError("sim::Engine::Simulate(): " + std::to_string(velocities.size()) +
                     " initial velocities for " + std::to_string(scene.objects.size()) +
                     " objects");
  }
  scenes::Validate(scene.timing, "sim::Engine::Simulate(): timing");
  RolloutDiagnostics local;
  RolloutDiagnostics* diag = diagnostics != nullptr ? diagnostics : &local;
  *diag = RolloutDiagnostics{};
  scenes::Trajectory out(scene.timing.frames, static_cast<int>(scene.objects.size()));
  if (contacts != nullptr) contacts->Begin(scene);
  DoSimulate(scene, velocities, &out, diag, contacts);
  if (contacts != nullptr) contacts->Finish();
  return out;
}

}  // namespace ft::sim
