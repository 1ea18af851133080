#include "sim/bullet/bullet_contacts.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <vector>

namespace ft::sim::bullet {

void ReportContacts(btCollisionDispatcher& dispatcher, int step, ContactLog* log) {
  std::vector<ContactPoint> points;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const int id0 = manifold->getBody0()->getUserIndex();
    const int id1 = manifold->getBody1()->getUserIndex();
    if (id0 == id1) continue;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& p = manifold->getContactPoint(c);
      if (p.getDistance() > 0.0) continue;
      // m_normalWorldOnB points from body 1 towards body 0: the impulse on body 0
      const btVector3& n = p.m_normalWorldOnB;
      const btVector3 mid = 0.5 * (p.getPositionWorldOnA() + p.getPositionWorldOnB());
      ContactPoint point;
      point.instance_a = std::min(id0, id1);
      point.instance_b = std::max(id0, id1);
      point.position = Eigen::Vector3d(mid.x(), mid.y(), mid.z());
      const double sign = id0 > id1 ? 1.0 : -1.0;
      point.normal = sign * Eigen::Vector3d(n.x(), n.y(), n.z());
      point.impulse = p.getAppliedImpulse();
      points.push_back(point);
    }
  }
  if (!points.empty()) log->RecordStep(step, points);
}

}  // namespace ft::sim::bullet
