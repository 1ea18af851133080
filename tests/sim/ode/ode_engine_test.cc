// ODE-specific checks for sim/ode/ode_engine.cc: per-thread library data, concurrent worlds,
// and the box-cylinder collider fallback.
#include "sim/ode/ode_engine.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "tests/sim/sim_test_util.h"

namespace ft::sim::ode {
namespace {

TEST(OdeEngineTest, NameAndVersion) {
  OdeEngine engine;
  EXPECT_EQ(engine.name(), "ode");
  EXPECT_THAT(engine.version(), ::testing::StartsWith("ODE 0."));
}

// Many short-lived threads, each using ODE for the first time (thread data is allocated on
// first use), four at a time, reproduce the sequential results bit for bit.
TEST(OdeEngineTest, ConcurrentThreadsMatchSequential) {
  const testing::SampledScenes cases = testing::SampleMoviA(8, 3, "ode-threads", 16);
  std::vector<std::vector<double>> sequential(cases.scenes.size()), concurrent(cases.scenes.size());
  OdeEngine engine;
  for (std::size_t k = 0; k < cases.scenes.size(); ++k) {
    sequential[k] = engine.Simulate(cases.scenes[k], cases.velocities[k]).data();
  }
  for (std::size_t first = 0; first < cases.scenes.size(); first += 4) {
    std::vector<std::thread> threads;
    for (std::size_t k = first; k < first + 4; ++k) {
      threads.emplace_back([&, k] {
        OdeEngine own;
        concurrent[k] = own.Simulate(cases.scenes[k], cases.velocities[k]).data();
      });
    }
    for (auto& t : threads) t.join();
  }
  for (std::size_t k = 0; k < cases.scenes.size(); ++k)
    EXPECT_EQ(concurrent[k], sequential[k]) << k;
}

// A cube (edge 1.4) and a cylinder (diameter and height 1.4) overlapping by ~15 cm in a pose
// (taken from a sampled rollout) where ODE's native box-cylinder collider reports no contact.
// Without gravity the engine must still see the contact and push them apart.
TEST(OdeEngineTest, BoxCylinderOverlapMissedByNativeColliderIsResolved) {
  scenes::SceneSpec s;
  s.gravity = Eigen::Vector3d::Zero();
  s.timing.fps = 12;
  s.timing.substeps = 20;
  s.timing.frames = 7;
  scenes::ObjectSpec cube, cylinder;
  cube.shape = scenes::Shape::kCube;
  cube.scale = 1.4;
  cube.mass = 2.7 * 1.4 * 1.4 * 1.4;
  cube.position = {1.6176480167881186, 1.4690953074896673, 2.2458021836207473};
  cube.rotation = Eigen::Quaterniond(0.37670135025202051, -0.42100865899607676,
                                     0.095399499951806674, 0.81960157221516783)
                      .normalized();
  cylinder.shape = scenes::Shape::kCylinder;
  cylinder.scale = 1.4;
  cylinder.mass = 2.7 * M_PI / 4 * 1.4 * 1.4 * 1.4;
  cylinder.position = {1.9731343077801249, 2.5894194625911977, 0.92496033190883364};
  cylinder.rotation = Eigen::Quaterniond(0.66290937551646634, -0.74200006332696622,
                                         0.061825628772655634, 0.078515332910283814)
                          .normalized();
  s.objects = {cube, cylinder};
  OdeEngine engine;
  RolloutDiagnostics diag;
  const scenes::Trajectory traj =
      engine.Simulate(s, scenes::InitialVelocities(2, Eigen::Vector3d::Zero()), &diag);
  EXPECT_GT(diag.max_penetration, 0.1);  // the ~15 cm overlap was seen
  const double before = (traj.Position(0, 1) - traj.Position(0, 0)).norm();
  const double after = (traj.Position(6, 1) - traj.Position(6, 0)).norm();
  EXPECT_GT(after, before + 0.1);
}

}  // namespace
}  // namespace ft::sim::ode
