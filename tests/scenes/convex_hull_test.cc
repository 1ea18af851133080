#include "scenes/convex_hull.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "scenes/procedural_meshes.h"

namespace ft::scenes {
namespace {

TEST(ConvexHullTest, HullOfConvexShapeIsItselfAndOfTorusIsADisc) {
  // a cone is convex: same volume; a torus's hull fills the hole: more volume
  const TriangleMesh cone = MakeProceduralMesh("cone");
  const TriangleMesh cone_hull = ConvexHull(cone, "cone");
  EXPECT_NO_THROW(ValidateMesh(cone_hull, "cone hull"));
  EXPECT_NEAR(ComputeMassProperties(cone_hull).volume, ComputeMassProperties(cone).volume, 1e-9);
  const TriangleMesh torus = MakeProceduralMesh("torus");
  const TriangleMesh torus_hull = ConvexHull(torus, "torus");
  EXPECT_NO_THROW(ValidateMesh(torus_hull, "torus hull"));
  EXPECT_GT(ComputeMassProperties(torus_hull).volume, 1.2 * ComputeMassProperties(torus).volume);
  EXPECT_LT(torus_hull.vertices.size(), torus.vertices.size());
  // every input point lies inside (or on) the hull: no facet has a point beyond it
  for (const auto& name : ProceduralShapeNames()) {
    const TriangleMesh m = MakeProceduralMesh(name);
    const TriangleMesh h = ConvexHull(m, name);
    for (const auto& t : h.triangles) {
      const Eigen::Vector3d n = (h.vertices[t[1]] - h.vertices[t[0]])
                                    .cross(h.vertices[t[2]] - h.vertices[t[0]])
                                    .normalized();
      for (const auto& v : m.vertices) ASSERT_LE(n.dot(v - h.vertices[t[0]]), 1e-9) << name;
    }
  }
}

TEST(ConvexHullTest, FlatPointsAreRejected) {
  TriangleMesh flat;
  for (int i = 0; i < 6; ++i) flat.vertices.emplace_back(i, i * i, 0);
  EXPECT_THROW(ConvexHull(flat, "flat"), InputError);
}

}  // namespace
}  // namespace ft::scenes
