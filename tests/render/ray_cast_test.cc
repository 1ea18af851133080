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

Ray RayFrom(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  Ray ray;
  ray.origin = origin;
  ray.direction = direction;
  return ray;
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

// Rays from every side at a rotated, scaled sphere: the hits lie on the simulated sphere (the
// shape Bullet and ODE collide) to 1e-9 m, with the radial normal, at the analytic distance.
TEST(SceneRayCaster, SphereHitsLieOnTheSimulatedSphere) {
  const MeshLibrary meshes;
  auto scene = OneObject(scenes::Shape::kSphere, 1.4, {0.3, -0.2, 3});
  scene.objects[0].rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 2, 3).normalized()));
  const SceneRayCaster caster(scene, meshes, Placement(scene));
  const Eigen::Vector3d centre = scene.objects[0].position;
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    Ray ray;
    const Eigen::Vector3d from = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    ray.origin = centre + 12.0 * from;
    const Eigen::Vector3d aim = centre + 0.75 * Eigen::Vector3d(g(rng), g(rng), g(rng)) / 1.7;
    ray.direction = (aim - ray.origin).normalized();
    const RayHit hit = caster.CastObject(ray, 1);
    const double miss =
        (ray.origin - centre - (ray.origin - centre).dot(ray.direction) * ray.direction).norm();
    if (hit.object != 1) {
      EXPECT_GT(miss, 0.7 - 1e-9);
      continue;
    }
    ++hits;
    EXPECT_NEAR(hit.local_point.norm(), 0.7, 1e-9);
    EXPECT_NEAR((hit.world_point - centre).norm(), 0.7, 1e-9);
    EXPECT_LT((hit.local_normal - hit.local_point / 0.7).norm(), 1e-12);
    const Eigen::Vector3d world = scene.objects[0].rotation * hit.local_point + centre;
    EXPECT_LT((world - hit.world_point).norm(), 1e-12);
    const double along = (centre - ray.origin).dot(ray.direction);
    EXPECT_NEAR(hit.distance, along - std::sqrt(0.49 - miss * miss), 1e-9);
  }
  EXPECT_GT(hits, 1000);
}

// A cylinder (axis local +z) seen from the side, from above and at random: side hits at the
// radius within the height, cap hits on the cap within the radius, analytic normals.
TEST(SceneRayCaster, CylinderHitsLieOnTheSimulatedCylinder) {
  const MeshLibrary meshes;
  const auto scene = OneObject(scenes::Shape::kCylinder, 1.4, {0, 0, 3});
  const SceneRayCaster caster(scene, meshes, Placement(scene));
  RayHit hit = caster.Cast(RayFrom({10, 0.1, 3.2}, {-1, 0, 0}));
  ASSERT_EQ(hit.object, 1);
  EXPECT_NEAR(hit.distance, 10 - std::sqrt(0.49 - 0.01), 1e-12);
  EXPECT_NEAR(hit.local_normal.z(), 0.0, 1e-15);
  // inside the radius 0.7 only as a disc: 0.64 < 0.7
  hit = caster.Cast(RayFrom({0.5, 0.4, 10}, {0, 0, -1}));
  ASSERT_EQ(hit.object, 1);
  EXPECT_NEAR(hit.distance, 10 - 3 - 0.7, 1e-12);
  EXPECT_EQ(hit.local_normal, Eigen::Vector3d(0, 0, 1));
  // outside the cap's disc (a square cap would be hit)
  EXPECT_EQ(caster.Cast(RayFrom({0.5, 0.5, 10}, {0, 0, -1})).object, kFloorId);

  std::mt19937 rng(2);
  std::normal_distribution<double> g;
  int caps = 0, sides = 0;
  for (int i = 0; i < 2000; ++i) {
    Ray ray;
    ray.origin =
        Eigen::Vector3d(0, 0, 3) + 12.0 * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d aim =
        Eigen::Vector3d(0, 0, 3) + 0.5 * Eigen::Vector3d(g(rng), g(rng), g(rng));
    ray.direction = (aim - ray.origin).normalized();
    hit = caster.CastObject(ray, 1);
    if (hit.object != 1) continue;
    const Eigen::Vector3d& p = hit.local_point;
    if (std::abs(hit.local_normal.z()) == 1.0) {
      ++caps;
      EXPECT_NEAR(std::abs(p.z()), 0.7, 1e-9);
      EXPECT_LE(p.head<2>().norm(), 0.7 + 1e-9);
      EXPECT_GT(hit.local_normal.z() * p.z(), 0.0);
    } else {
      ++sides;
      EXPECT_NEAR(p.head<2>().norm(), 0.7, 1e-9);
      EXPECT_LE(std::abs(p.z()), 0.7 + 1e-9);
      EXPECT_LT((hit.local_normal - Eigen::Vector3d(p.x(), p.y(), 0) / 0.7).norm(), 1e-9);
    }
    EXPECT_LT(hit.local_normal.dot(ray.direction), 0.0);  // facing the ray
  }
  EXPECT_GT(caps, 200);
  EXPECT_GT(sides, 200);
}

// CastObject sees its object behind another; Cast sees the nearer one.
TEST(SceneRayCaster, CastObjectIgnoresTheOthers) {
  const MeshLibrary meshes;
  auto scene = OneObject(scenes::Shape::kSphere, 1.0, {0, 0, 1});
  scenes::ObjectSpec front = scene.objects[0];
  front.shape = scenes::Shape::kCube;
  front.position = {0, 0, 4};
  scene.objects.push_back(front);
  const SceneRayCaster caster(scene, meshes, Placement(scene));
  Ray ray;
  ray.origin = {0, 0, 10};
  ray.direction = {0, 0, -1};
  EXPECT_EQ(caster.Cast(ray).object, 2);
  const RayHit hit = caster.CastObject(ray, 1);
  EXPECT_EQ(hit.object, 1);
  EXPECT_NEAR(hit.distance, 8.5, 1e-12);
  ray.origin = {3, 0, 10};
  EXPECT_EQ(caster.CastObject(ray, 1).object, kNoHit);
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
