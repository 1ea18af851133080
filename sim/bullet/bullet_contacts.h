#pragma once
// Internal to sim/bullet: the contact points Bullet's solver used in a step, for
// sim::ContactLog. Every rigid body's user index holds its instance id (0 = the floor).
#include "sim/contact_events.h"

class btCollisionDispatcher;

namespace ft::sim::bullet {

// Reports the touching manifold points (distance <= 0, the ones the solver processes with a
// contact processing threshold of 0) of the step just taken, as step `step`, each with the
// normal impulse the solver applied through it (btManifoldPoint::getAppliedImpulse()).
void ReportContacts(btCollisionDispatcher& dispatcher, int step, ContactLog* log);

}  // namespace ft::sim::bullet
