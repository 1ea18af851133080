// The engine conformance suite: every backend runs the same canonical cases, with stable ids
// "Engines/ConformanceTest.<Case>/<engine>". A known engine that is not compiled into this
// build is skipped, so the ids are the same in every build configuration.
//
// Unless a case says otherwise it uses the production step dt = 1/240 s and samples frames at
// a higher rate than 12 fps (fps * substeps = 240) so that events between frames are seen.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "scenes/preset.h"
#include "scenes/scene_sampler.h"
#include "scenes/shape.h"
#include "sim/engine_registry.h"
#include "sim/future_rollout.h"
#include "sim/rollout_check.h"
#include "tests/sim/sim_test_util.h"

namespace ft::sim {
namespace {

using scenes::Shape;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// the canonical engine names, plus whatever else the registry holds
std::vector<std::string> EngineNames() {
  std::set<std::string> names = {"bullet", "ode"};
  for (const auto& e : Engines().entries()) names.insert(e.name);
  return {names.begin(), names.end()};
}

using testing::AtRest;
using testing::MakeObject;
using testing::MakeScene;

double AngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

class ConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!Engines().Contains(GetParam())) {
      GTEST_SKIP() << "engine '" << GetParam() << "' is not compiled into this build";
    }
    engine_ = MakeEngine(GetParam());
  }

  scenes::Trajectory Run(const scenes::SceneSpec& s, const scenes::InitialVelocities& v,
                         RolloutDiagnostics* diag = nullptr) {
    return engine_->Simulate(s, v, diag);
  }

  std::unique_ptr<Engine> engine_;
};

TEST_P(ConformanceTest, NameAndVersion) {
  EXPECT_EQ(engine_->name(), GetParam());
  EXPECT_FALSE(engine_->version().empty());
}

// (a) Before the first contact every body is in free fall. Both engines integrate with
// semi-implicit (symplectic) Euler, v += g dt; x += v dt, whose solution after n steps is
// z_n = z0 - g dt^2 n (n + 1) / 2 = z0 - g t^2 / 2 - g t dt / 2: the integrator's own error is
// g t dt / 2 (explicit Euler has the same magnitude with the other sign). Horizontal motion
// and orientation are exact. The extra 1e-9 m covers double rounding over a few hundred steps.
TEST_P(ConformanceTest, FreeFallMatchesIntegrator) {
  const double z0 = 10.0;
  std::vector<scenes::ObjectSpec> objects = {
      MakeObject(Shape::kCube, 1.4, "metal", {-5, 0, z0},
                 Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()))),
      MakeObject(Shape::kCylinder, 0.7, "rubber", {0, 0, z0},
                 Eigen::Quaterniond(Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitX()))),
      MakeObject(Shape::kSphere, 1.4, "rubber", {5, 0, z0})};
  // 1.2 s of fall: z0 - 7.2 m, so the lowest point of any body stays above z = 2
  scenes::SceneSpec s = MakeScene(objects, 1.2);
  scenes::InitialVelocities v = {{0.5, -0.25, 0}, {0, 0.75, 0}, {-0.5, 0, 0}};
  const scenes::Trajectory traj = Run(s, v);

  const double g = -s.gravity.z();
  const double dt = s.timing.StepSeconds();
  for (int f = 0; f < traj.frames(); ++f) {
    const double t = f / s.timing.fps;
    for (int i = 0; i < traj.objects(); ++i) {
      SCOPED_TRACE("frame " + std::to_string(f) + " object " + std::to_string(i));
      const Eigen::Vector3d p = traj.Position(f, i);
      const Eigen::Vector3d p0 = s.objects[i].position;
      EXPECT_NEAR(p.x(), p0.x() + v[i].x() * t, 1e-9);
      EXPECT_NEAR(p.y(), p0.y() + v[i].y() * t, 1e-9);
      const double z_exact = p0.z() - 0.5 * g * t * t;
      EXPECT_LE(std::abs(p.z() - z_exact), 0.5 * g * t * dt + 1e-9) << "z " << p.z();
      EXPECT_LT(AngleBetween(traj.Rotation(f, i), s.objects[i].rotation), 1e-9);
    }
  }
}

// (b) A box dropped flat (or yawed) from 0.3 m comes to rest on its face at z = h / 2 and
// stays there. Tolerances: 3 mm for the rest height (the contact models let a resting body
// sink by their surface layer / slop, ~1 mm, plus a soft-constraint deflection of microns);
// 1 mm of drift and 1e-3 rad of rotation between t = 2 s and t = 5 s (a resting body has no
// physical reason to move at all).
TEST_P(ConformanceTest, BoxComesToRestWithoutDrift) {
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  std::vector<scenes::ObjectSpec> objects = {
      MakeObject(Shape::kCube, 0.7, "metal", {-3, 0, 0.35 + 0.3}),
      MakeObject(Shape::kCube, 1.4, "rubber", {3, 0, 0.7 + 0.3}, yaw),
      MakeObject(Shape::kCube, 1.0, "rubber", {0, 3, 0.5})};  // placed exactly at rest
  scenes::SceneSpec s = MakeScene(objects, 5.0, 12.0, 20);
  const scenes::Trajectory traj = Run(s, AtRest(s));
  const int settled = 2 * 12, last = traj.frames() - 1;
  for (int i = 0; i < traj.objects(); ++i) {
    SCOPED_TRACE("object " + std::to_string(i));
    const double h = s.objects[i].scale;
    for (int f = settled; f <= last; ++f) {
      EXPECT_NEAR(traj.Position(f, i).z(), 0.5 * h, 3e-3) << "frame " << f;
    }
    RecordProperty("rest_z_error_mm_" + std::to_string(i),
                   std::to_string(1e3 * (traj.Position(last, i).z() - 0.5 * h)));
    RecordProperty(
        "drift_mm_" + std::to_string(i),
        std::to_string(1e3 * (traj.Position(last, i) - traj.Position(settled, i)).norm()));
    EXPECT_LT((traj.Position(last, i) - traj.Position(settled, i)).norm(), 1e-3);
    EXPECT_LT(AngleBetween(traj.Rotation(last, i), traj.Rotation(settled, i)), 1e-3);
    // it landed on a face: the rotation is still a pure yaw of the placement
    const Eigen::Vector3d up = traj.Rotation(last, i) * Eigen::Vector3d::UnitZ();
    EXPECT_GT(up.z(), std::cos(1e-3));
  }
}

// (c) A rubber sphere (e = 0.7) dropped from h = 3 m (its lowest point) onto the floor
// (e = 0.5) bounces to (e_floor e_sphere)^2 h = 0.3675 m. Recorded at 240 fps with one step per
// frame. Tolerance: a time-stepping engine starts the rebound from wherever the body is on
// the step the contact is found, within one step's travel v_in dt of the true contact height
// (v_in = sqrt(2 g h) = 7.75 m/s, dt = 1/240 s: 3.2 cm), and v_in itself is discretised by
// g dt, which changes the apex by 2 e^2 h g dt / v_in (4 mm); plus 2 mm for contact softness.
TEST_P(ConformanceTest, SphereBounceMatchesRestitution) {
  const double h = 3.0, r = 0.5;
  std::vector<scenes::ObjectSpec> objects = {
      MakeObject(Shape::kSphere, 2 * r, "rubber", {0, 0, r + h})};
  scenes::SceneSpec s = MakeScene(objects, 1.2, 240.0, 1);
  const scenes::Trajectory traj = Run(s, AtRest(s));

  const double e = s.floor.restitution * s.objects[0].material.restitution;
  const double g = -s.gravity.z();
  const double dt = s.timing.StepSeconds();
  const double v_in = std::sqrt(2 * g * h);
  const double expected = e * e * h;
  const double tolerance = v_in * dt + 2 * e * e * h * g * dt / v_in + 2e-3;

  // the first impact is the lowest point; the apex is the highest point after it
  int impact = 0;
  for (int f = 1; f < traj.frames(); ++f) {
    if (traj.Position(f, 0).z() < traj.Position(impact, 0).z()) impact = f;
    if (traj.Position(f, 0).z() > traj.Position(f - 1, 0).z()) break;
  }
  double apex = -1;
  int apex_frame = impact;
  for (int f = impact; f < traj.frames(); ++f) {
    const double z = traj.Position(f, 0).z();
    if (z > apex) {
      apex = z;
      apex_frame = f;
    }
    if (z < apex - 1e-3) break;  // descending again
  }
  ASSERT_GT(impact, 0);
  ASSERT_LT(apex_frame, traj.frames() - 1) << "no apex within the recording";
  RecordProperty("apex_error_mm", std::to_string(1e3 * (apex - r - expected)));
  EXPECT_NEAR(apex - r, expected, tolerance)
      << "impact at frame " << impact << ", apex at frame " << apex_frame;
  // it went straight up: a vertical drop gives no sideways motion or spin
  EXPECT_LT(traj.Position(apex_frame, 0).head<2>().norm(), 1e-6);
}

// (d) Stacks placed exactly in resting contact stay put: a stack of three unit rubber cubes
// and a graded metal stack (1.4 / 1.0 / 0.7). Tolerance: 5 mm of displacement for any cube
// over 4 s (each of the three contact layers may settle by the engine's ~1 mm slop) and
// 0.01 rad of rotation (a resting stack has no physical reason to turn at all).
TEST_P(ConformanceTest, RestingStackStaysPut) {
  std::vector<scenes::ObjectSpec> objects = {
      MakeObject(Shape::kCube, 1.0, "rubber", {-2.5, 0, 0.5}),
      MakeObject(Shape::kCube, 1.0, "rubber", {-2.5, 0, 1.5}),
      MakeObject(Shape::kCube, 1.0, "rubber", {-2.5, 0, 2.5}),
      MakeObject(Shape::kCube, 1.4, "metal", {2.5, 0, 0.7}),
      MakeObject(Shape::kCube, 1.0, "metal", {2.5, 0, 1.9}),
      MakeObject(Shape::kCube, 0.7, "metal", {2.5, 0, 2.75})};
  scenes::SceneSpec s = MakeScene(objects, 4.0, 12.0, 20);
  const scenes::Trajectory traj = Run(s, AtRest(s));
  for (int i = 0; i < traj.objects(); ++i) {
    SCOPED_TRACE("cube " + std::to_string(i));
    double worst = 0, worst_angle = 0;
    for (int f = 0; f < traj.frames(); ++f) {
      worst = std::max(worst, (traj.Position(f, i) - s.objects[i].position).norm());
      worst_angle = std::max(worst_angle, AngleBetween(traj.Rotation(f, i), s.objects[i].rotation));
    }
    RecordProperty("displacement_mm_" + std::to_string(i), std::to_string(1e3 * worst));
    RecordProperty("rotation_rad_" + std::to_string(i), std::to_string(worst_angle));
    EXPECT_LT(worst, 5e-3);
    EXPECT_LT(worst_angle, 1e-2);
  }
}

// (e) Long rollouts of sampled movi-a scenes (8 s instead of 2 s, typical and 10-object
// scenes) never produce NaN/inf or a body through the floor, and rejections stay rare.
TEST_P(ConformanceTest, SampledScenesStayFinite) {
  scenes::PresetConfig typical = scenes::PresetByName("movi-a");
  scenes::PresetConfig crowded = typical;
  crowded.min_objects = crowded.max_objects = 10;
  int rollouts = 0, rejected = 0;
  for (int k = 0; k < 8; ++k) {
    const scenes::PresetConfig& config = k % 2 == 0 ? typical : crowded;
    scenes::SceneSpec scene = scenes::SampleScene(config, SceneSeed(2024, "conformance", k));
    scene.timing.frames = 8 * 12;
    for (int future = 0; future < 2; ++future) {
      SCOPED_TRACE("scene " + std::to_string(k) + " future " + std::to_string(future));
      const FutureRollout r = RollOutFuture(*engine_, scene, future);
      for (double x : r.trajectory.data()) ASSERT_TRUE(std::isfinite(x));
      EXPECT_EQ(r.rejections[static_cast<int>(RolloutFault::kNonFinite)], 0);
      EXPECT_EQ(r.rejections[static_cast<int>(RolloutFault::kBelowFloor)], 0);
      ++rollouts;
      rejected += r.attempt;
    }
  }
  // a rejection means the engine misbehaved (too fast, too deep); allow the odd one
  RecordProperty("rejected_attempts", rejected);
  EXPECT_LE(rejected, rollouts / 8) << rejected << " rejected attempts for " << rollouts;
}

// (f) Determinism: the same inputs give bit-identical trajectories, on a reused engine, on a
// fresh engine, and on two threads simulating concurrently with their own engines.
TEST_P(ConformanceTest, DeterministicAcrossRunsAndThreads) {
  const testing::SampledScenes cases = testing::SampleMoviA(6, 99, "determinism", 4);
  auto run_all = [&](Engine& engine) {
    std::vector<std::vector<double>> out;
    for (std::size_t k = 0; k < cases.scenes.size(); ++k) {
      out.push_back(engine.Simulate(cases.scenes[k], cases.velocities[k]).data());
    }
    return out;
  };
  const auto first = run_all(*engine_);
  EXPECT_EQ(run_all(*engine_), first) << "reused engine";
  EXPECT_EQ(run_all(*MakeEngine(GetParam())), first) << "fresh engine";

  std::vector<std::vector<double>> a, b;
  std::thread ta([&] { a = run_all(*MakeEngine(GetParam())); });
  std::thread tb([&] { b = run_all(*MakeEngine(GetParam())); });
  ta.join();
  tb.join();
  EXPECT_EQ(a, first) << "thread a";
  EXPECT_EQ(b, first) << "thread b";
}

// (g) A box sliding on the floor decelerates at mu g with mu = mu_box * mu_floor, in any
// direction (friction is isotropic). Measured from the mean velocity over the windows
// [0.1, 0.2] s and [0.5, 0.6] s (rubber: mu = 0.24 stops at 1.25 s; metal: mu = 0.12 at 2.5 s).
// Tolerance 5% of mu g: the normal force of a sliding box fluctuates around m g while its
// contact settles (soft constraints, iterative solvers), which scales the friction force.
// The sideways deviation from the launch direction must stay below 1 cm.
TEST_P(ConformanceTest, SlidingFrictionCombinesByProduct) {
  std::vector<scenes::ObjectSpec> objects = {MakeObject(Shape::kCube, 1.0, "rubber", {-3, -3, 0.5}),
                                             MakeObject(Shape::kCube, 1.0, "metal", {3, -3, 0.5})};
  scenes::SceneSpec s = MakeScene(objects, 0.7, 240.0, 1);
  const double speed = 3.0;
  const Eigen::Vector3d dir0(1, 0, 0), dir1 = Eigen::Vector3d(-1, 2, 0).normalized();
  const scenes::InitialVelocities v = {speed * dir0, speed * dir1};
  const scenes::Trajectory traj = Run(s, v);
  const double g = -s.gravity.z();
  auto mean_speed = [&](int i, double t0, double t1) {
    const int f0 = static_cast<int>(std::lround(t0 * s.timing.fps));
    const int f1 = static_cast<int>(std::lround(t1 * s.timing.fps));
    return (traj.Position(f1, i) - traj.Position(f0, i)).head<2>().norm() / (t1 - t0);
  };
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE("box " + std::to_string(i));
    const double mu = s.objects[i].material.friction * s.floor.friction;
    const double decel = (mean_speed(i, 0.1, 0.2) - mean_speed(i, 0.5, 0.6)) / 0.4;
    RecordProperty("decel_rel_error_" + std::to_string(i), std::to_string(decel / (mu * g) - 1));
    EXPECT_NEAR(decel, mu * g, 0.05 * mu * g);
    const Eigen::Vector3d d = v[i].normalized();
    const Eigen::Vector3d moved = traj.Position(traj.frames() - 1, i) - s.objects[i].position;
    EXPECT_LT((moved - moved.dot(d) * d).head<2>().norm(), 1e-2);
  }
}

// (h) Every pair of shapes collides: shape B dropped (tilted, off-centre) onto shape A resting
// on the floor never passes into it. Every shape here (scale 1) contains the ball of radius
// 0.5 around its centre, so interpenetration-free bodies keep their centres >= 1.0 m apart.
// B hits A at v = sqrt(2 g 0.2 m) = 2 m/s, i.e. v dt = 8.3 mm per 1/240 s step. Allowed:
// centres 1.5 cm closer than 1.0 m (the contact is found up to one step after the bodies
// meet, and the solver needs about one more step to stop the approach), and a deepest
// reported contact of 3 v dt = 2.5 cm (a tilted body that lands on its rim keeps rotating
// into the contact while positional correction, capped at ~1 m/s, pushes it out).
TEST_P(ConformanceTest, EveryShapePairCollides) {
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.45, Eigen::Vector3d(1, 1, 0).normalized()));
  for (Shape a : scenes::AllShapes()) {
    for (Shape b : scenes::AllShapes()) {
      SCOPED_TRACE(std::string(scenes::ShapeName(b)) + " onto " + scenes::ShapeName(a));
      // B starts 0.2 m above A's top face (1.0), measured from its rotated bounding box
      const double b_half = scenes::RotatedAabbHalfExtents(b, 1.0, tilt).z();
      std::vector<scenes::ObjectSpec> objects = {
          MakeObject(a, 1.0, "metal", {0, 0, 0.5}),
          MakeObject(b, 1.0, "metal", {0.15, -0.1, 1.0 + b_half + 0.2}, tilt)};
      scenes::SceneSpec s = MakeScene(objects, 2.5);
      RolloutDiagnostics diag;
      const scenes::Trajectory traj = Run(s, AtRest(s), &diag);
      double closest = 1e9;
      for (int f = 0; f < traj.frames(); ++f) {
        closest = std::min(closest, (traj.Position(f, 1) - traj.Position(f, 0)).norm());
      }
      RecordProperty(std::string("closest_") + scenes::ShapeName(b) + "_on_" + scenes::ShapeName(a),
                     std::to_string(closest));
      RecordProperty(std::string("depth_") + scenes::ShapeName(b) + "_on_" + scenes::ShapeName(a),
                     std::to_string(diag.max_penetration));
      EXPECT_GT(closest, 1.0 - 0.015);
      const double v_dt = std::sqrt(2 * 10.0 * 0.2) * s.timing.StepSeconds();
      EXPECT_LT(diag.max_penetration, 3 * v_dt);
      // something held B up: it ends resting on A or on the floor, never below its size
      EXPECT_GT(traj.Position(traj.frames() - 1, 1).z(), 0.5 - 0.01);
    }
  }
}

// (i) Bad input is rejected with a message naming the problem.
TEST_P(ConformanceTest, RejectsWrongVelocityCount) {
  scenes::SceneSpec s = MakeScene({MakeObject(Shape::kCube, 1.0, "metal", {0, 0, 2}),
                                   MakeObject(Shape::kSphere, 1.0, "metal", {2, 0, 2})},
                                  0.5);
  for (std::size_t count : {0, 1, 3}) {
    const scenes::InitialVelocities v(count, Eigen::Vector3d::Zero());
    EXPECT_THAT([&] { Run(s, v); },
                ThrowsMessage<InputError>(
                    HasSubstr(std::to_string(count) + " initial velocities for 2 objects")));
  }
  s.timing.frames = 1;
  EXPECT_THAT([&] { Run(s, AtRest(s)); }, ThrowsMessage<InputError>(HasSubstr("frames")));
}

INSTANTIATE_TEST_SUITE_P(Engines, ConformanceTest, ::testing::ValuesIn(EngineNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace ft::sim
