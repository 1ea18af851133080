#include "sim/bullet/hull_shape.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "scenes/convex_hull.h"

namespace ft::sim::bullet {
namespace {

// Hull-like point sets: a fine sphere, a cube's corners with every edge subdivided (many
// vertices tie on a face), random points, a set with duplicates (exact ties).
std::vector<std::vector<btVector3>> PointSets() {
  std::vector<std::vector<btVector3>> sets;
  std::vector<btVector3> sphere;
  const int stacks = 120, slices = 150;
  sphere.emplace_back(0, 0, 0.7);
  for (int i = 1; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const double t = M_PI * i / stacks, p = 2 * M_PI * j / slices;
      sphere.emplace_back(0.7 * std::sin(t) * std::cos(p), 0.7 * std::sin(t) * std::sin(p),
                          0.7 * std::cos(t));
    }
  }
  sphere.emplace_back(0, 0, -0.7);
  sets.push_back(sphere);
  std::vector<btVector3> cube;
  for (int i = 0; i <= 10; ++i) {
    for (int j = 0; j <= 10; ++j) {
      for (int k = 0; k <= 10; ++k) {
        if (i % 10 && j % 10 && k % 10) continue;  // the surface only
        cube.emplace_back(0.1 * i - 0.5, 0.1 * j - 0.5, 0.1 * k - 0.5);
      }
    }
  }
  sets.push_back(cube);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<btVector3> random;
  for (int i = 0; i < 5000; ++i) random.emplace_back(u(rng), u(rng), u(rng));
  sets.push_back(random);
  std::vector<btVector3> doubled = random;
  doubled.insert(doubled.end(), random.begin(), random.end());
  sets.push_back(doubled);
  return sets;
}

// Directions: random, along the axes and diagonals (ties on the cube's faces and edges),
// tiny, and unnormalised.
std::vector<btVector3> Directions(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  std::vector<btVector3> out;
  for (int i = 0; i < 3000; ++i) out.emplace_back(n(rng), n(rng), n(rng));
  for (int a = -1; a <= 1; ++a) {
    for (int b = -1; b <= 1; ++b) {
      for (int c = -1; c <= 1; ++c) {
        if (a || b || c) out.emplace_back(a, b, c);
      }
    }
  }
  out.emplace_back(1e-300, 0, 0);
  out.emplace_back(3, -2e-9, 7);
  return out;
}

// The scan: the first vertex of the largest dot product.
int ScanSupport(const std::vector<btVector3>& points, const btVector3& d) {
  int want = -1;
  btScalar best = -SIMD_INFINITY;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (points[i].dot(d) > best) {
      best = points[i].dot(d);
      want = i;
    }
  }
  return want;
}

TEST(HullShape, SupportIsBulletsScanVertexForEveryDirection) {
  std::mt19937_64 rng(11);
  const std::vector<btVector3> directions = Directions(rng);
  for (const auto& points : PointSets()) {
    btConvexHullShape reference;
    for (const btVector3& p : points) reference.addPoint(p, false);
    reference.recalcLocalAabb();
    const auto tree = std::make_shared<const HullTree>(points);
    HullShape shape(tree);
    EXPECT_EQ(shape.getShapeType(), CUSTOM_POLYHEDRAL_SHAPE_TYPE);
    ASSERT_EQ(shape.getNumPoints(), static_cast<int>(points.size()));
    for (const btVector3& d : directions) {
      const int want = ScanSupport(points, d);
      ASSERT_EQ(tree->SupportIndex(d), want) << d.x() << " " << d.y() << " " << d.z();
      const btVector3 got = shape.localGetSupportingVertexWithoutMargin(d);
      const btVector3 bullet = reference.localGetSupportingVertexWithoutMargin(d);
      ASSERT_EQ(got, bullet);
      // with the margin, and through Bullet's non-virtual entry points the collision tests use
      ASSERT_EQ(shape.localGetSupportingVertex(d), reference.localGetSupportingVertex(d));
      ASSERT_EQ(shape.localGetSupportVertexWithoutMarginNonVirtual(d),
                reference.localGetSupportVertexWithoutMarginNonVirtual(d));
      ASSERT_EQ(shape.localGetSupportVertexNonVirtual(d),
                reference.localGetSupportVertexNonVirtual(d));
    }
    // the same box, margin and bounding sphere as Bullet's hull
    btTransform pose;
    pose.setIdentity();
    pose.setOrigin(btVector3(0.3, -1, 2));
    btVector3 lo1, hi1, lo2, hi2;
    shape.getAabb(pose, lo1, hi1);
    reference.getAabb(pose, lo2, hi2);
    EXPECT_EQ(lo1, lo2);
    EXPECT_EQ(hi1, hi2);
    shape.getAabbNonVirtual(pose, lo1, hi1);
    reference.getAabbNonVirtual(pose, lo2, hi2);
    EXPECT_EQ(lo1, lo2);
    EXPECT_EQ(hi1, hi2);
    EXPECT_EQ(shape.getMarginNonVirtual(), reference.getMarginNonVirtual());
  }
}

// Qhull's hull of `points`: its vertices and faces, as the engine builds a mesh's tree.
std::pair<std::vector<btVector3>, std::vector<std::array<int, 3>>> Hull(
    const std::vector<btVector3>& points) {
  scenes::TriangleMesh mesh;
  for (const btVector3& p : points) mesh.vertices.emplace_back(p.x(), p.y(), p.z());
  const scenes::TriangleMesh hull = scenes::ConvexHull(mesh, "test points");
  std::vector<btVector3> vertices;
  for (const auto& v : hull.vertices) vertices.emplace_back(v.x(), v.y(), v.z());
  std::vector<std::array<int, 3>> faces;
  for (const auto& t : hull.triangles) faces.push_back({t.x(), t.y(), t.z()});
  return {vertices, faces};
}

TEST(HullShape, TheWalkOnAHullsSurfaceFindsTheScanVertexFromAnyStart) {
  std::mt19937_64 rng(12);
  const std::vector<btVector3> directions = Directions(rng);
  for (const auto& set : PointSets()) {
    const auto [points, faces] = Hull(set);
    const HullTree tree(points, HullSurface::Check(points, faces));
    ASSERT_TRUE(tree.walks()) << points.size() << " vertices";
    std::uniform_int_distribution<int> any(0, static_cast<int>(points.size()) - 1);
    int previous = -1;
    for (const btVector3& d : directions) {
      const int want = ScanSupport(points, d);
      ASSERT_EQ(tree.SupportIndex(d), want) << d.x() << " " << d.y() << " " << d.z();
      ASSERT_EQ(tree.SupportIndex(d, any(rng)), want) << d.x() << " " << d.y() << " " << d.z();
      ASSERT_EQ(tree.SupportIndex(d, previous), want);
      previous = want;
    }
    // a shape of the tree remembers its last answer as the next start
    HullShape shape(std::make_shared<const HullTree>(points, HullSurface::Check(points, faces)));
    btConvexHullShape reference;
    for (const btVector3& p : points) reference.addPoint(p, false);
    reference.recalcLocalAabb();
    for (const btVector3& d : directions) {
      ASSERT_EQ(shape.localGetSupportVertexNonVirtual(d),
                reference.localGetSupportVertexNonVirtual(d));
    }
  }
}

TEST(HullShape, ASurfaceThatIsNotAClosedConvexHullIsNotWalked) {
  // a fine sphere's hull with one vertex pushed out along its direction: still closed, but no
  // longer convex where the vertex's old faces meet
  auto [points, faces] = Hull(PointSets()[0]);
  ASSERT_NE(HullSurface::Check(points, faces), nullptr);
  std::vector<btVector3> bumped = points;
  bumped[7] *= 1.01;
  std::vector<btVector3> dented = points;
  dented[7] *= 0.99;
  EXPECT_EQ(HullSurface::Check(bumped, faces), nullptr);
  EXPECT_EQ(HullSurface::Check(dented, faces), nullptr);
  // a face missing, a face twice
  std::vector<std::array<int, 3>> open(faces.begin() + 1, faces.end());
  EXPECT_EQ(HullSurface::Check(points, open), nullptr);
  std::vector<std::array<int, 3>> twice = faces;
  twice.push_back(faces[0]);
  EXPECT_EQ(HullSurface::Check(points, twice), nullptr);
  // a vertex on no face
  std::vector<btVector3> extra = points;
  extra.emplace_back(0, 0, 0);
  EXPECT_EQ(HullSurface::Check(extra, faces), nullptr);
  // a scaled copy of a checked surface's points walks it to the scan vertex
  std::vector<btVector3> scaled = points;
  for (btVector3& p : scaled) p *= 0.37;
  const HullTree tree(scaled, HullSurface::Check(points, faces));
  std::mt19937_64 rng(13);
  for (const btVector3& d : Directions(rng))
    ASSERT_EQ(tree.SupportIndex(d, 0), ScanSupport(scaled, d));
}

TEST(HullShape, EmptyHullHasNoSupport) {
  const HullTree empty(std::vector<btVector3>{});
  EXPECT_EQ(empty.SupportIndex(btVector3(1, 0, 0)), -1);
}

}  // namespace
}  // namespace ft::sim::bullet
