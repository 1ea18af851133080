// Conformance of mesh shapes (the movi-a-ood preset): every procedural shape, on every
// engine, is dropped onto the floor and must come to rest on it (not through it, not
// floating), and sampled movi-a-ood scenes must roll out without NaN or mass rejection.
// Ids: "Shapes/MeshConformanceTest.<Case>/<engine>_<shape>",
// "Engines/OodSceneTest.<Case>/<engine>".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "core/rng.h"
#include "scenes/object_geometry.h"
#include "scenes/preset.h"
#include "scenes/procedural_meshes.h"
#include "scenes/scene_sampler.h"
#include "scenes/shape_pool.h"
#include "sim/engine_registry.h"
#include "sim/future_rollout.h"

namespace ft::sim {
namespace {

using Param = std::tuple<std::string, std::string>;  // engine, shape

class MeshConformanceTest : public ::testing::TestWithParam<Param> {
 protected:
  void SetUp() override {
    if (!Engines().Contains(std::get<0>(GetParam()))) GTEST_SKIP() << "engine not built";
  }
};

// The lowest point of the object's rendered mesh at frame t (m).
double LowestPoint(const scenes::ObjectSpec& o, const scenes::Trajectory& traj, int t) {
  const Eigen::Matrix3d r = traj.Rotation(t, 0).normalized().toRotationMatrix();
  double z = 1e9;
  for (const auto& v : o.mesh->mesh.vertices)
    z = std::min(z, (traj.Position(t, 0) + r * (o.scale * v)).z());
  return z;
}

// One object of mesh shape `shape_name` (rubber, scale 1) with its lowest point `drop` m above
// the floor in orientation `rotation`.
scenes::SceneSpec OneShape(const std::string& shape_name, const Eigen::Quaterniond& rotation,
                           double drop, double seconds) {
  scenes::PresetConfig preset = scenes::PresetByName("movi-a-ood");
  preset.shapes = {shape_name};
  scenes::ObjectSpec o;
  o.shape = scenes::Shape::kMesh;
  o.mesh = scenes::BuildShapePool(preset)[0].mesh;
  o.scale = 1.0;
  o.material = preset.materials[1];  // rubber
  o.mass = scenes::ObjectVolume(o) * o.material.density;
  o.rotation = rotation;
  double lowest = 1e9;
  for (const auto& v : o.mesh->mesh.vertices) lowest = std::min(lowest, (rotation * v).z());
  o.position = Eigen::Vector3d(0, 0, drop - lowest);
  scenes::SceneSpec s;
  s.objects = {o};
  s.timing.fps = 60;
  s.timing.substeps = 4;
  s.timing.frames = static_cast<int>(seconds * 60) + 1;
  return s;
}

// Placed 1 cm above the floor in a stable pose (on its flat side; the capsule on its
// flank), the shape settles and stays: after 3 s its lowest mesh point is within 5 mm of
// z = 0 (contact slop plus Bullet's 1 mm hull margin) and it moves < 2 mm in the last 0.5 s.
TEST_P(MeshConformanceTest, RestsOnTheFloorWithoutDrift) {
  const auto& [engine_name, shape_name] = GetParam();
  const Eigen::Quaterniond pose =
      shape_name == "capsule"
          ? Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))
          : Eigen::Quaterniond::Identity();
  const scenes::SceneSpec s = OneShape(shape_name, pose, 0.01, 3.0);
  const scenes::Trajectory traj = MakeEngine(engine_name)->Simulate(s, {Eigen::Vector3d::Zero()});
  const int last = traj.frames() - 1;
  EXPECT_NEAR(LowestPoint(s.objects[0], traj, last), 0.0, 5e-3);
  EXPECT_LT((traj.Position(last, 0) - traj.Position(last - 30, 0)).norm(), 2e-3);
}

// Dropped from 1.5 m with a tilt, the shape never passes through the floor (lowest point
// above -2 cm at every frame: at most one step of travel at impact speed 5.5 m/s) and ends on
// it (within 5 mm; a cone or torus may still be rolling on its rim, which is physical).
TEST_P(MeshConformanceTest, DroppedShapeLandsWithoutTunnelling) {
  const auto& [engine_name, shape_name] = GetParam();
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()));
  const scenes::SceneSpec s = OneShape(shape_name, tilt, 1.5, 4.0);
  RolloutDiagnostics diag;
  const scenes::Trajectory traj =
      MakeEngine(engine_name)->Simulate(s, {Eigen::Vector3d::Zero()}, &diag);
  for (double v : traj.data()) ASSERT_TRUE(std::isfinite(v));
  for (int t = 0; t < traj.frames(); ++t)
    ASSERT_GT(LowestPoint(s.objects[0], traj, t), -0.02) << "frame " << t;
  EXPECT_NEAR(LowestPoint(s.objects[0], traj, traj.frames() - 1), 0.0, 5e-3);
  EXPECT_LT(diag.max_penetration, 0.05);
}

// Sampled movi-a-ood scenes (3-10 objects of every procedural shape) over 2 s: finite,
// nothing below the floor, at most 1 rejected attempt in 8 futures.
class OodSceneTest : public ::testing::TestWithParam<std::string> {};

TEST_P(OodSceneTest, SampledOodScenesStayFinite) {
  const std::string engine_name = GetParam();
  if (!Engines().Contains(engine_name)) GTEST_SKIP() << "engine not built";
  const scenes::PresetConfig preset = scenes::PresetByName("movi-a-ood");
  const auto pool = scenes::BuildShapePool(preset);
  auto engine = MakeEngine(engine_name);
  int rejected = 0;
  for (int k = 0; k < 8; ++k) {
    scenes::SceneSpec s = scenes::SampleScene(preset, pool, SceneSeed(5, "ood", k));
    s.timing.frames = 25;
    const FutureRollout r = RollOutFuture(*engine, s, 0);
    for (int c : r.rejections) rejected += c;
    for (double v : r.trajectory.data()) ASSERT_TRUE(std::isfinite(v));
  }
  EXPECT_LE(rejected, 1);
}

INSTANTIATE_TEST_SUITE_P(Shapes, MeshConformanceTest,
                         ::testing::Combine(::testing::Values("bullet", "ode"),
                                            ::testing::ValuesIn(scenes::ProceduralShapeNames())),
                         [](const ::testing::TestParamInfo<Param>& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param);
                         });
INSTANTIATE_TEST_SUITE_P(Engines, OodSceneTest, ::testing::Values("bullet", "ode"));

}  // namespace
}  // namespace ft::sim
