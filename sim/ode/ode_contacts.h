#pragma once
// Internal to sim/ode: the contact joints of a step, for sim::ContactLog. Each joint gets a
// dJointFeedback slot, read after dWorldStep for the force the joint applied.
#include <ode/ode.h>

#include <vector>

#include "sim/contact_events.h"

namespace ft::sim::ode {

class OdeContactRecorder {
 public:
  // Room for every contact joint one step of a scene with `objects` bodies can create (at
  // most `per_pair` per pair, pairs with the floor included): the slots never move.
  OdeContactRecorder(int objects, int per_pair);

  // The feedback slot of a contact joint made from `geom`, whose geom g1 belongs to instance
  // `id1` and g2 to `id2` (0 = the floor). ODE's normal points out of g2 into g1.
  dJointFeedback* Add(int id1, int id2, const dContactGeom& geom);
  // After dWorldStep: reports this step's joints as step `step` of length `dt` (the normal
  // impulse is the joint's force on g1's body along the normal, times dt) and clears them.
  void Report(int step, double dt, ContactLog* log);

 private:
  struct Joint {
    int id1 = 0, id2 = 0;
    dContactGeom geom{};
  };
  std::vector<Joint> joints_;
  std::vector<dJointFeedback> feedback_;
};

}  // namespace ft::sim::ode
