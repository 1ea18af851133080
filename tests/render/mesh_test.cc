#include "render/mesh.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "core/error.h"
#include "render/mesh_bvh.h"
#include "scenes/object_geometry.h"
#include "scenes/procedural_meshes.h"
#include "scenes/shape.h"

namespace ft::render {
namespace {

using scenes::Shape;

// Signed volume by the divergence theorem: positive for outward (CCW) winding.
double SignedVolume(const Mesh& m) {
  double v = 0.0;
  for (int t = 0; t < m.triangle_count(); ++t) {
    const Eigen::Vector3d a = m.positions[m.indices[3 * t]].cast<double>();
    const Eigen::Vector3d b = m.positions[m.indices[3 * t + 1]].cast<double>();
    const Eigen::Vector3d c = m.positions[m.indices[3 * t + 2]].cast<double>();
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

// Every edge (between welded positions) is used once in each direction: closed and oriented.
bool ClosedAndConsistent(const Mesh& m) {
  auto key = [&](std::uint32_t i) {
    const auto& p = m.positions[i];
    return std::make_tuple(std::lround(p.x() * 1e5), std::lround(p.y() * 1e5),
                           std::lround(p.z() * 1e5));
  };
  std::map<std::pair<decltype(key(0)), decltype(key(0))>, int> edges;
  for (int t = 0; t < m.triangle_count(); ++t) {
    for (int e = 0; e < 3; ++e) {
      edges[{key(m.indices[3 * t + e]), key(m.indices[3 * t + (e + 1) % 3])}]++;
    }
  }
  for (const auto& [edge, count] : edges) {
    if (count != 1) return false;
    auto it = edges.find({edge.second, edge.first});
    if (it == edges.end() || it->second != 1) return false;
  }
  return true;
}

class ShapeMeshTest : public ::testing::TestWithParam<Shape> {};

TEST_P(ShapeMeshTest, IsClosedOutwardAndClose) {
  const Mesh m = MakeShapeMesh(GetParam());
  ASSERT_EQ(m.normals.size(), m.positions.size());
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (std::uint32_t i : m.indices) ASSERT_LT(i, m.positions.size());
  EXPECT_TRUE(ClosedAndConsistent(m));
  // the tessellated volume is within 4% of the exact unit volume (and never above it)
  const double v = SignedVolume(m), exact = scenes::UnitVolume(GetParam());
  EXPECT_GT(v, 0.96 * exact);
  EXPECT_LE(v, exact * (1 + 1e-6));
  // unit normals; each triangle's face normal agrees with its vertex normals
  for (const auto& n : m.normals) EXPECT_NEAR(n.norm(), 1.0f, 1e-5f);
  for (int t = 0; t < m.triangle_count(); ++t) {
    const Eigen::Vector3f a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
                          c = m.positions[m.indices[3 * t + 2]];
    const Eigen::Vector3f face = (b - a).cross(c - a).normalized();
    for (int k = 0; k < 3; ++k) EXPECT_GT(face.dot(m.normals[m.indices[3 * t + k]]), 0.7f);
  }
  // vertices lie on the exact shape: inside the support in every axis direction
  for (const auto& p : m.positions) {
    for (int a = 0; a < 3; ++a) {
      const double extent = scenes::LocalSupport(GetParam(), 1.0, Eigen::Vector3d::Unit(a))[a];
      EXPECT_LE(std::abs(p[a]), extent + 1e-6);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, ShapeMeshTest,
                         ::testing::Values(Shape::kCube, Shape::kCylinder, Shape::kSphere),
                         [](const auto& info) {
                           return std::string(scenes::ShapeName(info.param));
                         });

TEST(Mesh, LeanTriangleCounts) {
  EXPECT_EQ(MakeCubeMesh().triangle_count(), 12);
  EXPECT_EQ(MakeCylinderMesh(32).triangle_count(), 4 * 32 - 4);
  EXPECT_EQ(MakeSphereMesh(2).triangle_count(), 320);
  const MeshLibrary library;
  EXPECT_LE(library.Get(Shape::kSphere).triangle_count(), 500);
  EXPECT_NEAR(library.Get(Shape::kSphere).BoundingRadius(), 0.5, 1e-6);
  EXPECT_NEAR(library.Get(Shape::kCube).BoundingRadius(), std::sqrt(0.75), 1e-6);
}

// The impostor proxies contain their shapes: every face plane lies outside the sphere of
// radius 0.5 (the sphere), outside the radius and the caps (the cylinder), and not far out.
TEST(Mesh, ProxiesContainTheExactShapes) {
  const MeshLibrary library;
  for (Shape shape : {Shape::kSphere, Shape::kCylinder}) {
    const Mesh& m = library.Proxy(shape);
    EXPECT_EQ(m.triangle_count(), library.Get(shape).triangle_count());
    EXPECT_GT(SignedVolume(m), 0.0);
    for (int t = 0; t < m.triangle_count(); ++t) {
      const Eigen::Vector3d a = m.positions[m.indices[3 * t]].cast<double>();
      const Eigen::Vector3d b = m.positions[m.indices[3 * t + 1]].cast<double>();
      const Eigen::Vector3d c = m.positions[m.indices[3 * t + 2]].cast<double>();
      const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
      // the plane's distance from the centre, and the shape's support in the normal direction
      const double plane = n.dot(a);
      const double support =
          shape == Shape::kSphere ? 0.5 : 0.5 * n.head<2>().norm() + 0.5 * std::abs(n.z());
      EXPECT_GE(plane, support) << scenes::ShapeName(shape) << " face " << t;
      EXPECT_LT(plane, support * 1.01) << scenes::ShapeName(shape) << " face " << t;
    }
  }
  EXPECT_THROW(library.Proxy(Shape::kCube), InputError);
}

TEST(Mesh, RejectsBadDetail) {
  EXPECT_THROW(MakeCylinderMesh(2), InputError);
  EXPECT_THROW(MakeSphereMesh(7), InputError);
  MeshDetail detail;
  detail.cylinder_segments = 0;
  EXPECT_THROW(MeshLibrary{detail}, InputError);
}

scenes::SceneSpec SceneOf(const std::vector<std::shared_ptr<const scenes::MeshShape>>& shapes) {
  scenes::SceneSpec scene;
  for (const auto& shape : shapes) {
    scenes::ObjectSpec o;
    o.shape = Shape::kMesh;
    o.mesh = shape;
    scene.objects.push_back(o);
  }
  return scene;
}

TEST(MeshLibrary, SceneMeshesAreBuiltOnceAndKeptForLaterScenes) {
  const auto torus =
      scenes::MakeMeshShape("torus", "procedural", scenes::MakeProceduralMesh("torus"), "test");
  const auto gear =
      scenes::MakeMeshShape("gear", "procedural", scenes::MakeProceduralMesh("gear"), "test");
  MeshLibrary library;
  const scenes::SceneSpec first = SceneOf({torus, gear, torus});
  library.SetSceneMeshes(first);
  ASSERT_EQ(library.scene_meshes().size(), 2u);  // in order of first use
  EXPECT_EQ(library.SceneMeshIndex(first.objects[2]), 0);
  EXPECT_EQ(library.SceneMeshIndex(first.objects[1]), 1);
  const Mesh* torus_mesh = &library.Get(first.objects[0]);
  const MeshBvh* torus_bvh = &library.Bvh(first.objects[0]);
  EXPECT_EQ(torus_bvh->triangle_count(), torus_mesh->triangle_count());
  EXPECT_EQ(library.Bvh(first.objects[1]).triangle_count(),
            library.Get(first.objects[1]).triangle_count());

  // a scene without the torus, then one with it again: the same mesh and hierarchy
  const scenes::SceneSpec second = SceneOf({gear});
  library.SetSceneMeshes(second);
  ASSERT_EQ(library.scene_meshes().size(), 1u);
  EXPECT_THROW(library.Get(first.objects[0]), InputError);  // not this scene's
  const scenes::SceneSpec third = SceneOf({gear, torus});
  library.SetSceneMeshes(third);
  EXPECT_EQ(library.SceneMeshIndex(third.objects[1]), 1);
  EXPECT_EQ(&library.Get(third.objects[1]), torus_mesh);
  EXPECT_EQ(&library.Bvh(third.objects[1]), torus_bvh);
  // primitives have their hierarchies too
  scenes::ObjectSpec cube;
  EXPECT_EQ(library.Bvh(cube).triangle_count(), 12);
}

}  // namespace
}  // namespace ft::render
