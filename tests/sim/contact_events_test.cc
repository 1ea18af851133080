// Collision events from the engines' own contacts (sim/contact_events.h), on every compiled-in
// backend: a dropped sphere's first impact (time and impulse), a head-on collision of two
// spheres, a box at rest, and that recording contacts leaves the rollout unchanged.
#include "sim/contact_events.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "sim/engine_registry.h"
#include "tests/sim/sim_test_util.h"

namespace ft::sim {
namespace {

using scenes::Shape;
using testing::AtRest;
using testing::MakeObject;
using testing::MakeScene;

class ContactEventsTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!Engines().Contains(GetParam())) GTEST_SKIP() << GetParam() << " not compiled in";
    engine_ = MakeEngine(GetParam());
  }
  std::vector<CollisionEvent> Events(const scenes::SceneSpec& s,
                                     const scenes::InitialVelocities& v) {
    ContactLog log;
    engine_->Simulate(s, v, nullptr, &log);
    return log.events();
  }
  std::unique_ptr<Engine> engine_;
};

// A sphere dropped from rest, its lowest point h above the floor, at the production step
// (12 fps x 20 substeps): the first event is with the floor, found within one step of
// t = sqrt(2 h / g), with the impulse m (1 + e) sqrt(2 g h) of a bounce of restitution e.
TEST_P(ContactEventsTest, DroppedSphereHitsTheFloorOnTimeWithTheBounceImpulse) {
  for (double h : {0.5, 1.0, 2.0}) {
    const double r = 0.5;
    scenes::SceneSpec s =
        MakeScene({MakeObject(Shape::kSphere, 2 * r, "rubber", {0, 0, r + h})}, 1.5, 12.0, 20);
    const std::vector<CollisionEvent> events = Events(s, AtRest(s));
    ASSERT_FALSE(events.empty()) << "h = " << h;
    const CollisionEvent& first = events.front();
    const double g = -s.gravity.z(), dt = s.timing.StepSeconds();
    const double e = s.floor.restitution * s.objects[0].material.restitution;
    const double expected_time = std::sqrt(2 * h / g);
    const double expected_impulse = s.objects[0].mass * (1 + e) * std::sqrt(2 * g * h);
    SCOPED_TRACE("h = " + std::to_string(h));
    EXPECT_EQ(first.instances[0], 0);
    EXPECT_EQ(first.instances[1], 1);
    EXPECT_NEAR(first.time, expected_time, dt);
    EXPECT_EQ(first.frame, first.step / s.timing.substeps + 1);
    EXPECT_NEAR(first.impulse, expected_impulse, 0.05 * expected_impulse);
    EXPECT_NEAR(first.normal.z(), 1.0, 1e-6);
    EXPECT_NEAR(first.position.z(), 0.0, 0.05);
    EXPECT_NEAR(first.position.head<2>().norm(), 0.0, 1e-6);
    RecordProperty("impulse_error_percent_h" + std::to_string(static_cast<int>(10 * h)),
                   std::to_string(100 * (first.impulse / expected_impulse - 1)));
  }
}

// Two spheres in zero gravity sent at each other: exactly one event, naming both, when their
// surfaces meet (gap / closing speed), with the impulse of a head-on collision of equal
// masses, m / 2 (1 + e) v_rel.
TEST_P(ContactEventsTest, TwoSpheresSentAtEachOtherGiveOneEvent) {
  const double r = 0.5, x0 = 2.0, v = 1.9;
  scenes::SceneSpec s = MakeScene({MakeObject(Shape::kSphere, 2 * r, "metal", {-x0, 0, 3}),
                                   MakeObject(Shape::kSphere, 2 * r, "metal", {x0, 0, 3})},
                                  1.5, 12.0, 20);
  s.gravity = Eigen::Vector3d::Zero();
  const scenes::InitialVelocities velocities = {{v, 0, 0}, {-v, 0, 0}};
  const std::vector<CollisionEvent> events = Events(s, velocities);
  ASSERT_EQ(events.size(), 1u);
  const CollisionEvent& e = events[0];
  EXPECT_EQ(e.instances[0], 1);
  EXPECT_EQ(e.instances[1], 2);
  EXPECT_NEAR(e.time, (2 * x0 - 2 * r) / (2 * v), s.timing.StepSeconds());
  EXPECT_NEAR(e.normal.x(), 1.0, 1e-6) << "the impulse on instance 2 points along +x";
  EXPECT_NEAR(e.position.x(), 0.0, 0.05);
  const double restitution = s.objects[0].material.restitution * s.objects[1].material.restitution;
  const double expected = 0.5 * s.objects[0].mass * (1 + restitution) * 2 * v;
  EXPECT_NEAR(e.impulse, expected, 0.05 * expected);
}

// A cube placed exactly at rest on the floor for 4 s: its lasting contact is no collision,
// and no stream of micro-contacts either.
TEST_P(ContactEventsTest, BoxAtRestGivesNoEvents) {
  for (double scale : {0.7, 1.4}) {
    scenes::SceneSpec s = MakeScene({MakeObject(Shape::kCube, scale, "rubber", {0, 0, scale / 2}),
                                     MakeObject(Shape::kCube, scale, "metal", {3, 0, scale / 2})},
                                    4.0, 12.0, 20);
    EXPECT_TRUE(Events(s, AtRest(s)).empty()) << "scale " << scale;
  }
}

// On sampled movi-a scenes: recording contacts leaves the trajectory bit-identical, and every
// event is well formed.
TEST_P(ContactEventsTest, RecordingLeavesTheRolloutUnchanged) {
  const testing::SampledScenes sampled = testing::SampleMoviA(6, 7, "events", 3);
  for (std::size_t k = 0; k < sampled.scenes.size(); ++k) {
    const scenes::SceneSpec& s = sampled.scenes[k];
    ContactLog log;
    const auto plain = engine_->Simulate(s, sampled.velocities[k]);
    const auto recorded = engine_->Simulate(s, sampled.velocities[k], nullptr, &log);
    EXPECT_EQ(plain.data(), recorded.data()) << "scene " << k;
    EXPECT_FALSE(log.events().empty()) << "objects fall onto the floor in every movi-a scene";
    const int steps = (s.timing.frames - 1) * s.timing.substeps;
    for (const CollisionEvent& e : log.events()) {
      EXPECT_LT(e.instances[0], e.instances[1]);
      EXPECT_LE(e.instances[1], static_cast<int>(s.objects.size()));
      EXPECT_GE(e.step, 0);
      EXPECT_LT(e.step, steps);
      EXPECT_GE(e.frame, 1);
      EXPECT_LT(e.frame, s.timing.frames);
      EXPECT_NEAR(e.normal.norm(), 1.0, 1e-9);
      EXPECT_GT(e.impulse, 0.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Engines, ContactEventsTest, ::testing::Values("bullet", "ode"),
                         [](const auto& info) { return info.param; });

// The log itself: a persistent contact is one event, a gap of kGapSteps steps starts a new
// one, and a contact whose impulse changes the velocity by less than kMinDeltaV is dropped.
TEST(ContactLogTest, PersistenceGapsAndThreshold) {
  scenes::SceneSpec s = MakeScene({MakeObject(Shape::kSphere, 1.0, "rubber", {0, 0, 1})}, 1.0);
  const double m = s.objects[0].mass;
  ContactPoint p;
  p.instance_a = 0;
  p.instance_b = 1;
  ContactLog log;
  log.Begin(s);
  p.impulse = m * 1.0;                                                  // 1 m/s
  for (int step = 10; step < 40; step += 2) log.RecordStep(step, {p});  // gaps of 1 step
  p.impulse = m * 0.1;                                                  // 0.1 m/s: resting
  log.RecordStep(40 + ContactLog::kGapSteps, {p});
  p.impulse = m * 2.0;
  log.RecordStep(60, {p});
  log.Finish();
  ASSERT_EQ(log.events().size(), 2u);
  EXPECT_EQ(log.events()[0].step, 10);
  // the impact window: steps 10 and 12 of steps 10..12
  EXPECT_NEAR(log.events()[0].impulse, 2 * m, 1e-12);
  EXPECT_EQ(log.events()[1].step, 60);
  EXPECT_EQ(log.events()[1].frame, 60 / s.timing.substeps + 1);
}

}  // namespace
}  // namespace ft::sim
