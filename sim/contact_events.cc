#include "sim/contact_events.h"

#include <algorithm>
#include <tuple>

#include "core/error.h"

namespace ft::sim {

void ContactLog::Begin(const scenes::SceneSpec& scene) {
  inverse_masses_.assign(scene.objects.size() + 1, 0.0);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    inverse_masses_[i + 1] = 1.0 / scene.objects[i].mass;
  }
  dt_ = scene.timing.StepSeconds();
  substeps_ = scene.timing.substeps;
  open_.clear();
  events_.clear();
}

void ContactLog::Decide(Open* open) {
  open->closed = true;
  const CollisionEvent& e = open->event;
  const double delta_v =
      e.impulse * (inverse_masses_[e.instances[0]] + inverse_masses_[e.instances[1]]);
  if (delta_v >= kMinDeltaV) events_.push_back(e);
}

void ContactLog::RecordStep(int step, const std::vector<ContactPoint>& points) {
  // this step's contact per pair: total impulse, weighted position and normal
  struct Sum {
    double impulse = 0.0;
    Eigen::Vector3d weighted_position = Eigen::Vector3d::Zero();
    Eigen::Vector3d weighted_normal = Eigen::Vector3d::Zero();
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    int count = 0;
  };
  std::map<std::pair<int, int>, Sum> pairs;
  for (const ContactPoint& p : points) {
    FT_CHECK(p.instance_a < p.instance_b && p.instance_a >= 0 &&
             p.instance_b < static_cast<int>(inverse_masses_.size()));
    Sum& s = pairs[{p.instance_a, p.instance_b}];
    const double impulse = std::max(p.impulse, 0.0);
    s.impulse += impulse;
    s.weighted_position += impulse * p.position;
    s.weighted_normal += impulse * p.normal;
    s.position += p.position;
    s.normal += p.normal;
    ++s.count;
  }

  // contacts whose impact window ended before this step are decided
  for (auto& [pair, open] : open_) {
    if (!open.closed && step >= open.event.step + kImpactSteps) Decide(&open);
  }

  for (const auto& [pair, s] : pairs) {
    auto it = open_.find(pair);
    if (it != open_.end() && step - it->second.last_step < kGapSteps) {
      // the same contact: its impact window collects the impulse
      Open& open = it->second;
      open.last_step = step;
      if (!open.closed) open.event.impulse += s.impulse;
      continue;
    }
    // a new contact
    if (it != open_.end() && !it->second.closed) Decide(&it->second);
    Open open;
    open.last_step = step;
    CollisionEvent& e = open.event;
    e.step = step;
    e.time = step * dt_;
    e.frame = step / substeps_ + 1;
    e.instances = {pair.first, pair.second};
    const bool weighted = s.impulse > 0.0;
    e.position = weighted ? Eigen::Vector3d(s.weighted_position / s.impulse)
                          : Eigen::Vector3d(s.position / s.count);
    const Eigen::Vector3d n = weighted ? s.weighted_normal : s.normal;
    e.normal = n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
    e.impulse = s.impulse;
    open_[pair] = open;
  }
}

void ContactLog::Finish() {
  for (auto& [pair, open] : open_) {
    if (!open.closed) Decide(&open);
  }
  std::sort(events_.begin(), events_.end(), [](const CollisionEvent& a, const CollisionEvent& b) {
    return std::tie(a.step, a.instances) < std::tie(b.step, b.instances);
  });
}

}  // namespace ft::sim
