#include "scenes/overlap.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "scenes/scene_sampler.h"

namespace ft::scenes {
namespace {

PosedShape At(Shape s, double scale, Eigen::Vector3d p,
              Eigen::Quaterniond q = Eigen::Quaterniond::Identity()) {
  return {s, nullptr, scale, p, q};
}

TEST(OverlapTest, SpheresOverlapExactlyWhenCentresAreCloserThanTheRadii) {
  Rng rng(3);
  for (int i = 0; i < 2000; ++i) {
    const double sa = rng.Uniform(0.5, 2), sb = rng.Uniform(0.5, 2);
    const Eigen::Vector3d pa(rng.Uniform(-2, 2), rng.Uniform(-2, 2), rng.Uniform(-2, 2));
    const Eigen::Vector3d pb(rng.Uniform(-2, 2), rng.Uniform(-2, 2), rng.Uniform(-2, 2));
    const double gap = (pa - pb).norm() - 0.5 * (sa + sb);
    if (std::abs(gap) < 1e-6) continue;
    EXPECT_EQ(ShapesOverlap(At(Shape::kSphere, sa, pa), At(Shape::kSphere, sb, pb)), gap < 0)
        << "gap " << gap;
  }
}

// Independent reference for two boxes: the separating axis theorem over 15 axes.
bool BoxesOverlapSat(const PosedShape& a, const PosedShape& b) {
  const Eigen::Matrix3d ra = a.rotation.toRotationMatrix(), rb = b.rotation.toRotationMatrix();
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 3; ++i) {
    axes.push_back(ra.col(i));
    axes.push_back(rb.col(i));
    for (int j = 0; j < 3; ++j) axes.push_back(ra.col(i).cross(rb.col(j)));
  }
  const Eigen::Vector3d d = b.position - a.position;
  for (const auto& axis : axes) {
    if (axis.norm() < 1e-9) continue;
    const Eigen::Vector3d n = axis.normalized();
    const double ea = 0.5 * a.scale * (ra.transpose() * n).cwiseAbs().sum();
    const double eb = 0.5 * b.scale * (rb.transpose() * n).cwiseAbs().sum();
    if (std::abs(d.dot(n)) > ea + eb) return false;
  }
  return true;
}

TEST(OverlapTest, RotatedBoxesAgreeWithTheSeparatingAxisTheorem) {
  Rng rng(4);
  int overlapping = 0;
  for (int i = 0; i < 3000; ++i) {
    const PosedShape a = At(Shape::kCube, rng.Uniform(0.5, 1.5),
                            {rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)},
                            UniformRotation(rng.Uniform(), rng.Uniform(), rng.Uniform()));
    const PosedShape b = At(Shape::kCube, rng.Uniform(0.5, 1.5),
                            {rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)},
                            UniformRotation(rng.Uniform(), rng.Uniform(), rng.Uniform()));
    const bool expected = BoxesOverlapSat(a, b);
    overlapping += expected;
    EXPECT_EQ(ShapesOverlap(a, b), expected) << "case " << i;
  }
  EXPECT_GT(overlapping, 300);  // both outcomes are exercised
  EXPECT_LT(overlapping, 2700);
}

TEST(OverlapTest, CylinderCases) {
  // two upright unit cylinders side by side: touching at distance 1, apart beyond
  EXPECT_TRUE(
      ShapesOverlap(At(Shape::kCylinder, 1, {0, 0, 0}), At(Shape::kCylinder, 1, {0.99, 0, 0})));
  EXPECT_FALSE(
      ShapesOverlap(At(Shape::kCylinder, 1, {0, 0, 0}), At(Shape::kCylinder, 1, {1.01, 0, 0})));
  // stacked: the faces meet at distance 1 along z
  EXPECT_FALSE(
      ShapesOverlap(At(Shape::kCylinder, 1, {0, 0, 0}), At(Shape::kCylinder, 1, {0, 0, 1.01})));
  EXPECT_TRUE(
      ShapesOverlap(At(Shape::kCylinder, 1, {0, 0, 0}), At(Shape::kCylinder, 1, {0, 0, 0.99})));
  // diagonal: a sphere near the rim of a cylinder, just outside the rounded corner region
  const Eigen::Vector3d dir = Eigen::Vector3d(1, 0, 1).normalized();
  EXPECT_FALSE(ShapesOverlap(At(Shape::kCylinder, 1, {0, 0, 0}),
                             At(Shape::kSphere, 1, Eigen::Vector3d(0.5, 0, 0.5) + dir * 0.51)));
  EXPECT_TRUE(ShapesOverlap(At(Shape::kCylinder, 1, {0, 0, 0}),
                            At(Shape::kSphere, 1, Eigen::Vector3d(0.5, 0, 0.5) + dir * 0.49)));
}

}  // namespace
}  // namespace ft::scenes
