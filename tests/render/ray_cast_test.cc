#include "render/ray_cast.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "render_test_util.h"

namespace ft::render {
namespace {

TEST(IntersectTriangle, HitsInsideAndMissesOutside) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  const Eigen::Vector3d down(0, 0, -1);
  EXPECT_NEAR(IntersectTriangle({0.2, 0.2, 3}, down, a, b, c), 3.0, 1e-15);
  EXPECT_NEAR(IntersectTriangle({0.2, 0.2, -3}, -down, a, b, c), 3.0, 1e-15);  // two-sided
  EXPECT_LT(IntersectTriangle({0.6, 0.6, 3}, down, a, b, c), 0.0);
  EXPECT_LT(IntersectTriangle({0.2, 0.2, 3}, -down, a, b, c), 0.0);  // behind the origin
  EXPECT_LT(IntersectTriangle({0.2, 0.2, 3}, Eigen::Vector3d(1, 0, 0), a, b, c), 0.0);
}

scenes::SceneSpec OneObject(scenes::Shape shape, double scale, const Eigen::Vector3d& position) {
  scenes::SceneSpec scene;
  scenes::ObjectSpec o;
  o.shape = shape;
  o.scale = scale;
  o.position = position;
  scene.objects.push_back(o);
  return scene;
}

std::vector<Pose> Placement(const scenes::SceneSpec& scene) {
  return PosesAt(PlacementTrajectory(scene), 0);
}

TEST(SceneRayCaster, CubeFaceAtItsExactDistance) {
  const MeshLibrary meshes;
  const auto scene = OneObject(scenes::Shape::kCube, 1.4, {0, 0, 2});
  const SceneRayCaster caster(scene, meshes, Placement(scene));
  Ray ray;
  ray.origin = {0.1, -0.2, 10};
  ray.direction = {0, 0, -1};
  const RayHit hit = caster.Cast(ray);
  EXPECT_EQ(hit.object, 1);
  EXPECT_NEAR(hit.distance, 10 - 2 - 0.7, 1e-12);
  EXPECT_NEAR(hit.local_point.z(), 0.7, 1e-12);
  EXPECT_NEAR(hit.local_point.x(), 0.1, 1e-12);
}

TEST(SceneRayCaster, FloorBelowAndNothingAbove) {
  const MeshLibrary meshes;
  const auto scene = OneObject(scenes::Shape::kSphere, 0.7, {5, 5, 2});
  const SceneRayCaster caster(scene, meshes, Placement(scene));
  Ray ray;
  ray.origin = {0, 0, 3};
  ray.direction = Eigen::Vector3d(1, 0, -1).normalized();
  RayHit hit = caster.Cast(ray);
  EXPECT_EQ(hit.object, kFloorId);
  EXPECT_NEAR(hit.world_point.x(), 3.0, 1e-12);
  EXPECT_EQ(hit.world_point.z(), 0.0);
  EXPECT_EQ(hit.local_point, hit.world_point);
  ray.direction = Eigen::Vector3d(1, 0, 1).normalized();
  EXPECT_EQ(caster.Cast(ray).object, kNoHit);
}

TEST(SceneRayCaster, SphereHitsLieOnTheTessellatedSurface) {
  const MeshLibrary meshes;
  const auto scene = OneObject(scenes::Shape::kSphere, 1.4, {0, 0, 3});
  const SceneRayCaster caster(scene, meshes, Placement(scene));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  for (int i = 0; i < 200; ++i) {
    Ray ray;
    ray.origin = {u(rng), u(rng), 10};
    if (ray.origin.head<2>().norm() > 0.6) continue;  // inside the silhouette
    ray.direction = {0, 0, -1};
    const RayHit hit = caster.Cast(ray);
    ASSERT_EQ(hit.object, 1);
    // inside the exact sphere of radius 0.7, within the level-2 icosphere's < 4% sag
    EXPECT_LE(hit.local_point.norm(), 0.7 + 1e-9);
    EXPECT_GT(hit.local_point.norm(), 0.7 * 0.96);
    EXPECT_LT((hit.world_point - (hit.local_point + Eigen::Vector3d(0, 0, 3))).norm(), 1e-12);
  }
}

TEST(SceneRayCaster, NearestObjectWinsAndRotationIsApplied) {
  const MeshLibrary meshes;
  auto scene = OneObject(scenes::Shape::kCube, 1.0, {0, 0, 1});
  scenes::ObjectSpec front = scene.objects[0];
  front.position = {0, 0, 4};
  front.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()));
  scene.objects.push_back(front);
  const SceneRayCaster caster(scene, meshes, Placement(scene));
  Ray ray;
  ray.origin = {0, 0, 10};
  ray.direction = {0, 0, -1};
  const RayHit hit = caster.Cast(ray);
  EXPECT_EQ(hit.object, 2);
  // the local point maps back to the world point through the object's pose
  const Eigen::Vector3d world = front.rotation * hit.local_point + front.position;
  EXPECT_LT((world - hit.world_point).norm(), 1e-12);
  EXPECT_NEAR(hit.local_point.z(), 0.5, 1e-12);  // on the top face of the tilted cube
}

TEST(SceneRayCaster, RejectsPoseCountMismatch) {
  const MeshLibrary meshes;
  const auto scene = OneObject(scenes::Shape::kCube, 1.0, {0, 0, 1});
  EXPECT_THROW(SceneRayCaster(scene, meshes, {}), InputError);
}

}  // namespace
}  // namespace ft::render
