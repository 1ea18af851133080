#include "scenes/triangle_mesh.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/error.h"
#include "scenes/procedural_meshes.h"

namespace ft::scenes {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// An axis-aligned box [0, a] x [0, b] x [0, c] with outward winding.
TriangleMesh Box(double a, double b, double c) {
  TriangleMesh m;
  for (int k = 0; k < 8; ++k) m.vertices.emplace_back(k & 1 ? a : 0, k & 2 ? b : 0, k & 4 ? c : 0);
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m.triangles.emplace_back(t[0], t[1], t[2]);
  return m;
}

TEST(TriangleMeshTest, BoxMassPropertiesAreExact) {
  const MassProperties m = ComputeMassProperties(Box(1, 2, 3));
  EXPECT_NEAR(m.volume, 6.0, 1e-12);
  EXPECT_NEAR((m.centroid - Eigen::Vector3d(0.5, 1, 1.5)).norm(), 0, 1e-12);
  // unit density: Ixx = V (b^2 + c^2) / 12
  EXPECT_NEAR(m.inertia(0, 0), 6.0 * (4 + 9) / 12, 1e-12);
  EXPECT_NEAR(m.inertia(1, 1), 6.0 * (1 + 9) / 12, 1e-12);
  EXPECT_NEAR(m.inertia(2, 2), 6.0 * (1 + 4) / 12, 1e-12);
  EXPECT_NEAR(m.inertia(0, 1), 0, 1e-12);
}

TEST(TriangleMeshTest, ProceduralShapesMatchTheirClosedForms) {
  // a 48-gon cone and 48x16 torus converge to the analytic volumes (polygon area factor)
  const double k48 = 48 * std::sin(2 * M_PI / 48) / (2 * M_PI);
  EXPECT_NEAR(ComputeMassProperties(MakeCone(0.5, 1, 48)).volume, M_PI * 0.25 / 3 * k48, 1e-9);
  EXPECT_NEAR(ComputeMassProperties(MakeCone(0.5, 1, 48)).centroid.z(), 0.25, 1e-9);
  const double k16 = 16 * std::sin(2 * M_PI / 16) / (2 * M_PI);
  const double torus = 2 * M_PI * M_PI * 0.35 * 0.15 * 0.15;
  EXPECT_NEAR(ComputeMassProperties(MakeTorus(0.35, 0.15, 480, 16)).volume, torus * k16,
              1e-3 * torus);
  for (const auto& name : ProceduralShapeNames()) {
    SCOPED_TRACE(name);
    const TriangleMesh m = MakeProceduralMesh(name);
    const MassProperties p = ComputeMassProperties(m);
    EXPECT_GT(p.volume, 0.01);
    EXPECT_LT(p.centroid.norm(), 1e-9);  // centred on the centre of mass
    // principal frame: off-diagonal inertia vanishes
    EXPECT_LT(std::abs(p.inertia(0, 1)) + std::abs(p.inertia(0, 2)) + std::abs(p.inertia(1, 2)),
              1e-9 + 1e-6 * p.inertia.trace());
    // unit bounding box: the largest side is 1
    Eigen::Vector3d lo = m.vertices[0], hi = m.vertices[0];
    for (const auto& v : m.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    EXPECT_NEAR((hi - lo).maxCoeff(), 1.0, 1e-12);
  }
}

TEST(TriangleMeshTest, NormalizationRotatesIntoThePrincipalFrame) {
  TriangleMesh m = Box(1, 2, 4);
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (auto& v : m.vertices) v = r * v + Eigen::Vector3d(5, 6, 7);
  const TriangleMesh n = NormalizeMesh(m, "box");
  const MassProperties p = ComputeMassProperties(n);
  EXPECT_LT(p.centroid.norm(), 1e-9);
  EXPECT_LT(std::abs(p.inertia(0, 1)) + std::abs(p.inertia(0, 2)) + std::abs(p.inertia(1, 2)),
            1e-9);
  // the long side (4) is now an axis of length 1; the others scale with it
  const Eigen::Vector3d half = MeshAabbHalfExtents(n, 1.0, Eigen::Matrix3d::Identity());
  std::vector<double> sides = {2 * half.x(), 2 * half.y(), 2 * half.z()};
  std::sort(sides.begin(), sides.end());
  EXPECT_NEAR(sides[0], 0.25, 1e-9);
  EXPECT_NEAR(sides[1], 0.5, 1e-9);
  EXPECT_NEAR(sides[2], 1.0, 1e-9);
}

TEST(TriangleMeshTest, BadMeshesAreRejectedWithTheirName) {
  TriangleMesh empty;
  EXPECT_THAT([&] { ValidateMesh(empty, "a.obj"); },
              ThrowsMessage<InputError>(HasSubstr("a.obj: the mesh is empty")));
  TriangleMesh nan = Box(1, 1, 1);
  nan.vertices[3].x() = std::nan("");
  EXPECT_THAT([&] { ValidateMesh(nan, "b.obj"); },
              ThrowsMessage<InputError>(HasSubstr("vertex 3 is not finite")));
  TriangleMesh range = Box(1, 1, 1);
  range.triangles[2][1] = 99;
  EXPECT_THAT([&] { ValidateMesh(range, "c.obj"); },
              ThrowsMessage<InputError>(HasSubstr("out of range")));
  TriangleMesh inside_out = Box(1, 1, 1);
  for (auto& t : inside_out.triangles) std::swap(t[1], t[2]);
  EXPECT_THAT([&] { ValidateMesh(inside_out, "d.obj"); },
              ThrowsMessage<InputError>(HasSubstr("does not bound a solid")));
  TriangleMesh open = Box(1, 1, 1);
  open.triangles.resize(6);  // half the faces: an open, non-manifold shell
  EXPECT_THAT([&] { ValidateMesh(open, "e.obj"); },
              ThrowsMessage<InputError>(HasSubstr("e.obj: the mesh is not closed")));
  TriangleMesh doubled = Box(1, 1, 1);
  doubled.triangles.push_back(doubled.triangles[0]);
  EXPECT_THAT([&] { ValidateMesh(doubled, "f.obj"); },
              ThrowsMessage<InputError>(HasSubstr("not a manifold")));
}

}  // namespace
}  // namespace ft::scenes
