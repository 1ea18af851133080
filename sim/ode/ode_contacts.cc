#include "sim/ode/ode_contacts.h"

#include <algorithm>

#include "core/error.h"

namespace ft::sim::ode {

OdeContactRecorder::OdeContactRecorder(int objects, int per_pair) {
  const std::size_t pairs = static_cast<std::size_t>(objects) * (objects + 1) / 2;
  joints_.reserve(pairs * per_pair);
  feedback_.reserve(pairs * per_pair);
}

dJointFeedback* OdeContactRecorder::Add(int id1, int id2, const dContactGeom& geom) {
  FT_CHECK(feedback_.size() < feedback_.capacity());  // slots must not move
  joints_.push_back({id1, id2, geom});
  feedback_.push_back(dJointFeedback{});
  return &feedback_.back();
}

void OdeContactRecorder::Report(int step, double dt, ContactLog* log) {
  std::vector<ContactPoint> points;
  points.reserve(joints_.size());
  for (std::size_t k = 0; k < joints_.size(); ++k) {
    const Joint& j = joints_[k];
    const Eigen::Vector3d n(j.geom.normal[0], j.geom.normal[1], j.geom.normal[2]);
    const dReal* f1 = feedback_[k].f1;
    ContactPoint p;
    p.instance_a = std::min(j.id1, j.id2);
    p.instance_b = std::max(j.id1, j.id2);
    p.position = Eigen::Vector3d(j.geom.pos[0], j.geom.pos[1], j.geom.pos[2]);
    // the impulse on g1 is along +n; instance_b is g1's when id1 > id2
    p.normal = j.id1 > j.id2 ? n : Eigen::Vector3d(-n);
    p.impulse = (f1[0] * n.x() + f1[1] * n.y() + f1[2] * n.z()) * dt;
    points.push_back(p);
  }
  if (!points.empty()) log->RecordStep(step, points);
  joints_.clear();
  feedback_.clear();
}

}  // namespace ft::sim::ode
