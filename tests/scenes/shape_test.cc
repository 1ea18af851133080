#include "scenes/shape.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace ft::scenes {
namespace {

TEST(ShapeTest, NamesRoundTripAndUnknownIsAnError) {
  for (Shape s : AllShapes()) EXPECT_EQ(ShapeFromName(ShapeName(s)), s);
  EXPECT_THROW(ShapeFromName("torus"), InputError);
}

TEST(ShapeTest, UnitVolumes) {
  EXPECT_DOUBLE_EQ(UnitVolume(Shape::kCube), 1.0);
  EXPECT_DOUBLE_EQ(UnitVolume(Shape::kCylinder), M_PI * 0.25);
  EXPECT_DOUBLE_EQ(UnitVolume(Shape::kSphere), 4.0 / 3.0 * M_PI * 0.125);
}

TEST(ShapeTest, InertiaOfKnownSolids) {
  // cube of edge 2, mass 3: m a^2 / 6 = 2
  EXPECT_DOUBLE_EQ(PrincipalInertia(Shape::kCube, 2.0, 3.0).x(), 2.0);
  // sphere of radius 1, mass 5: 2/5 m r^2 = 2
  EXPECT_DOUBLE_EQ(PrincipalInertia(Shape::kSphere, 2.0, 5.0).z(), 2.0);
  // cylinder r = 1, h = 2, m = 12: Izz = m r^2 / 2 = 6, Ixx = m (3 r^2 + h^2) / 12 = 7
  const Eigen::Vector3d c = PrincipalInertia(Shape::kCylinder, 2.0, 12.0);
  EXPECT_DOUBLE_EQ(c.z(), 6.0);
  EXPECT_DOUBLE_EQ(c.x(), 7.0);
}

TEST(ShapeTest, RotatedAabbs) {
  const Eigen::Quaterniond z45(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d cube = RotatedAabbHalfExtents(Shape::kCube, 1.0, z45);
  EXPECT_NEAR(cube.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(cube.z(), 0.5, 1e-12);
  // a cylinder of scale 2 lying along x: half length 1 along x, radius 1 across
  const Eigen::Quaterniond y90(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d cyl = RotatedAabbHalfExtents(Shape::kCylinder, 2.0, y90);
  EXPECT_NEAR(cyl.x(), 1.0, 1e-12);
  EXPECT_NEAR(cyl.y(), 1.0, 1e-12);
  EXPECT_NEAR(cyl.z(), 1.0, 1e-12);
  // a tilted cylinder: compare with the extreme of dense surface samples
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d half = RotatedAabbHalfExtents(Shape::kCylinder, 1.0, tilt);
  Eigen::Vector3d sampled = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3600; ++k) {
    const double a = 2 * M_PI * k / 3600;
    for (double z : {-0.5, 0.5}) {
      const Eigen::Vector3d p = tilt * Eigen::Vector3d(0.5 * std::cos(a), 0.5 * std::sin(a), z);
      sampled = sampled.cwiseMax(p.cwiseAbs());
    }
  }
  EXPECT_NEAR((half - sampled).cwiseAbs().maxCoeff(), 0.0, 1e-6);
}

TEST(ShapeTest, SupportPointsAreExtreme) {
  const Eigen::Vector3d d(0.3, -0.4, 0.866);
  EXPECT_EQ(LocalSupport(Shape::kCube, 1.0, d), Eigen::Vector3d(0.5, -0.5, 0.5));
  EXPECT_NEAR((LocalSupport(Shape::kSphere, 1.0, d) - 0.5 * d.normalized()).norm(), 0, 1e-12);
  const Eigen::Vector3d c = LocalSupport(Shape::kCylinder, 1.0, d);
  EXPECT_NEAR(std::hypot(c.x(), c.y()), 0.5, 1e-12);
  EXPECT_EQ(c.z(), 0.5);
}

}  // namespace
}  // namespace ft::scenes
