#include "render/mesh_bvh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "render/ray_cast.h"
#include "scenes/object_geometry.h"
#include "scenes/procedural_meshes.h"

namespace ft::render {
namespace {

// The meshes the casts meet: the procedural shapes as drawn, the cube, a fine sphere, a soup
// of random triangles of every size, and a mesh whose every triangle appears twice (ties).
struct NamedMesh {
  std::string name;
  Mesh mesh;
};

Mesh RandomSoup(int triangles, std::mt19937_64& rng) {
  std::uniform_real_distribution<float> pos(-0.5f, 0.5f), size(0.0f, 0.3f);
  Mesh m;
  for (int t = 0; t < triangles; ++t) {
    const Eigen::Vector3f a(pos(rng), pos(rng), pos(rng));
    const float s = t % 7 == 0 ? 1e-4f : size(rng);  // some tiny ones
    for (const Eigen::Vector3f& p :
         {a, Eigen::Vector3f(a + s * Eigen::Vector3f(pos(rng), pos(rng), pos(rng))),
          Eigen::Vector3f(a + s * Eigen::Vector3f(pos(rng), pos(rng), pos(rng)))}) {
      m.positions.push_back(p);
      m.normals.push_back(Eigen::Vector3f::UnitZ());
      m.indices.push_back(static_cast<std::uint32_t>(m.indices.size()));
    }
  }
  return m;
}

Mesh Doubled(const Mesh& in) {
  Mesh m = in;
  m.indices.insert(m.indices.end(), in.indices.begin(), in.indices.end());
  return m;
}

std::vector<NamedMesh> TestMeshes() {
  std::vector<NamedMesh> out;
  for (const auto& name : scenes::ProceduralShapeNames()) {
    out.push_back({name, MakeTriangleMesh(scenes::MakeProceduralMesh(name))});
  }
  out.push_back({"cube", MakeCubeMesh()});
  out.push_back({"sphere-5120", MakeSphereMesh(4)});
  std::mt19937_64 rng(7);
  out.push_back({"soup", RandomSoup(3000, rng)});
  out.push_back({"doubled-gear", Doubled(MakeTriangleMesh(scenes::MakeProceduralMesh("gear")))});
  return out;
}

Eigen::Vector3d RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

// A mix of rays: from outside at the mesh, from inside, through vertices and edge midpoints
// (hits shared by neighbouring triangles), grazing along triangle planes, along the axes (a
// zero direction component), with limits that cut some hits off.
struct TestRay {
  Eigen::Vector3d origin, direction;
  double limit;
};

std::vector<TestRay> TestRays(const Mesh& mesh, int count, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.6, 0.6), unit(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, mesh.triangle_count() - 1);
  const auto corner = [&](int tri, int k) {
    return mesh.positions[mesh.indices[3 * tri + k]].cast<double>();
  };
  std::vector<TestRay> rays;
  for (int i = 0; i < count; ++i) {
    TestRay r;
    r.limit = i % 5 == 0 ? 1.5 + 3 * unit(rng) : std::numeric_limits<double>::infinity();
    const int tri = pick(rng);
    Eigen::Vector3d target(u(rng), u(rng), u(rng));
    switch (i % 6) {
      case 0:  // at a vertex
        target = corner(tri, i % 3);
        break;
      case 1:  // at an edge's midpoint
        target = 0.5 * (corner(tri, 0) + corner(tri, 1));
        break;
      case 2: {  // at a point inside a triangle
        const double a = unit(rng), b = unit(rng) * (1 - a);
        target = corner(tri, 0) + a * (corner(tri, 1) - corner(tri, 0)) +
                 b * (corner(tri, 2) - corner(tri, 0));
        break;
      }
      default:
        break;
    }
    if (i % 11 == 0) {
      // from inside the mesh's box
      r.origin = Eigen::Vector3d(u(rng), u(rng), u(rng));
      r.direction = RandomUnit(rng);
    } else if (i % 13 == 0) {
      // grazing: through a triangle's centroid at 1e-7 .. 1e-3 rad to its plane
      const Eigen::Vector3d c = (corner(tri, 0) + corner(tri, 1) + corner(tri, 2)) / 3;
      const Eigen::Vector3d n =
          (corner(tri, 1) - corner(tri, 0)).cross(corner(tri, 2) - corner(tri, 0)).normalized();
      const Eigen::Vector3d along = n.cross(RandomUnit(rng)).normalized();
      const double angle = std::pow(10.0, -7 + 4 * unit(rng));
      r.direction = (std::cos(angle) * along + std::sin(angle) * n).normalized();
      r.origin = c - 3 * r.direction;
    } else if (i % 17 == 0) {
      // along an axis, so two direction components are zero
      const int axis = i % 3;
      r.direction = Eigen::Vector3d::Unit(axis) * (i % 2 ? 1 : -1);
      r.origin = target - 3 * r.direction;
    } else {
      r.origin = 3 * RandomUnit(rng);
      r.direction = (target - r.origin).normalized();
    }
    // the caster's rays are scaled by 1 / object scale: not unit
    if (i % 7 == 0) r.direction *= 1 / 0.7;
    rays.push_back(r);
  }
  return rays;
}

TEST(MeshBvh, SameHitsAsEveryTriangleOnRandomRays) {
  std::mt19937_64 rng(2024);
  for (const NamedMesh& m : TestMeshes()) {
    const MeshBvh bvh(m.mesh);
    ASSERT_EQ(bvh.triangle_count(), m.mesh.triangle_count()) << m.name;
    int hits = 0, checked = 0;
    for (const TestRay& r : TestRays(m.mesh, 4000, rng)) {
      const TriangleHit want = NearestTriangleBruteForce(m.mesh, r.origin, r.direction, r.limit);
      const TriangleHit got = bvh.Nearest(r.origin, r.direction, r.limit);
      ++checked;
      ASSERT_EQ(got.triangle, want.triangle) << m.name << " ray " << checked;
      if (want.triangle < 0) {
        EXPECT_EQ(got.t, std::numeric_limits<double>::infinity());
        continue;
      }
      ++hits;
      // the same double, so the same hit point (well within 1e-12 m)
      ASSERT_EQ(got.t, want.t) << m.name << " ray " << checked;
      const Eigen::Vector3d a = r.origin + got.t * r.direction;
      const Eigen::Vector3d b = r.origin + want.t * r.direction;
      EXPECT_LE((a - b).norm(), 1e-12);
      EXPECT_GT(got.t, 0.0);
      EXPECT_LT(got.t, r.limit);
    }
    // most rays aim at the mesh: the comparison covers hits, not only misses
    EXPECT_GT(hits, checked / 4) << m.name;
  }
}

// Whether `t` along the ray is within `pad` of triangle `tri`'s bounding box: a hit that
// lies on its triangle, not the rounding noise of a ray in the triangle's plane.
bool OnItsTriangle(const Mesh& mesh, int tri, const Eigen::Vector3d& origin,
                   const Eigen::Vector3d& direction, double t, double pad) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d p = mesh.positions[mesh.indices[3 * tri + k]].cast<double>();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d x = origin + t * direction;
  return ((x - lo).array() >= -pad).all() && ((hi - x).array() >= -pad).all();
}

TEST(MeshBvh, RaysInATrianglesPlaneAgreeWhereTheHitIsOnItsTriangle) {
  // a ray in a triangle's plane (to rounding) makes IntersectTriangle's determinant rounding
  // noise; the reference may then report a "hit" far from the triangle, which no box holds.
  // Every hit that lies on its triangle is found alike.
  std::mt19937_64 rng(99);
  for (const NamedMesh& m : TestMeshes()) {
    const MeshBvh bvh(m.mesh);
    const double pad = kBvhPad * m.mesh.BoundingRadius();
    std::uniform_int_distribution<int> pick(0, m.mesh.triangle_count() - 1);
    int agree = 0, noise = 0;
    for (int i = 0; i < 1000; ++i) {
      const int tri = pick(rng);
      const auto corner = [&](int k) {
        return m.mesh.positions[m.mesh.indices[3 * tri + k]].cast<double>();
      };
      const Eigen::Vector3d n = (corner(1) - corner(0)).cross(corner(2) - corner(0));
      const Eigen::Vector3d along = n.cross(RandomUnit(rng)).normalized();
      const Eigen::Vector3d origin = (corner(0) + corner(1) + corner(2)) / 3 - 3 * along;
      const double inf = std::numeric_limits<double>::infinity();
      const TriangleHit want = NearestTriangleBruteForce(m.mesh, origin, along, inf);
      const TriangleHit got = bvh.Nearest(origin, along, inf);
      if (want.triangle >= 0 && !OnItsTriangle(m.mesh, want.triangle, origin, along, want.t, pad)) {
        ++noise;
        continue;
      }
      ASSERT_EQ(got.triangle, want.triangle) << m.name << " ray " << i;
      ASSERT_EQ(got.t, want.t) << m.name << " ray " << i;
      ++agree;
    }
    EXPECT_GT(agree, 900) << m.name << " (" << noise << " rounding-noise hits)";
  }
}

TEST(MeshBvh, TiesGoToTheLowestTriangleIndex) {
  // every triangle twice: triangle i and i + n are hit at the same t; the lower index wins
  const Mesh once = MakeCubeMesh();
  const Mesh twice = Doubled(once);
  const MeshBvh bvh(twice);
  const TriangleHit hit = bvh.Nearest({0.1, 0.2, 3}, {0, 0, -1}, 10.0);
  ASSERT_GE(hit.triangle, 0);
  EXPECT_LT(hit.triangle, once.triangle_count());
  EXPECT_EQ(hit.triangle, NearestTriangleBruteForce(twice, {0.1, 0.2, 3}, {0, 0, -1}, 10).triangle);
  EXPECT_DOUBLE_EQ(hit.t, 2.5);
}

TEST(MeshBvh, LimitIsExclusiveAndMissesAreMisses) {
  const Mesh cube = MakeCubeMesh();
  const MeshBvh bvh(cube);
  // the top face is 2.5 away
  EXPECT_EQ(bvh.Nearest({0, 0, 3}, {0, 0, -1}, 2.5).triangle, -1);
  EXPECT_GE(bvh.Nearest({0, 0, 3}, {0, 0, -1}, 2.5000001).triangle, 0);
  EXPECT_EQ(bvh.Nearest({0, 0, 3}, {0, 0, 1}, 100).triangle, -1);   // pointing away
  EXPECT_EQ(bvh.Nearest({2, 0, 3}, {0, 0, -1}, 100).triangle, -1);  // beside it
  const MeshBvh empty{Mesh()};
  EXPECT_EQ(empty.Nearest({0, 0, 3}, {0, 0, -1}, 100).triangle, -1);
}

TEST(MeshBvh, CornersAreTheMeshPositionsAndTheTreeIsDeep) {
  const Mesh sphere = MakeSphereMesh(5);  // 20480 triangles
  const MeshBvh bvh(sphere);
  EXPECT_GT(bvh.node_count(), sphere.triangle_count() / 4);
  EXPECT_EQ(bvh.bounding_radius(), sphere.BoundingRadius());
  for (int tri = 0; tri < sphere.triangle_count(); tri += 97) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(bvh.Corner(tri, k), sphere.positions[sphere.indices[3 * tri + k]].cast<double>());
    }
  }
}

TEST(SceneRayCaster, MeshObjectsHitTheBruteForceTriangle) {
  // a torus knot posed and scaled in a scene, cast in the world: the distance is the brute
  // force's on the object's unit-mesh ray
  scenes::SceneSpec scene;
  scenes::ObjectSpec o;
  o.shape = scenes::Shape::kMesh;
  o.mesh = scenes::MakeMeshShape("torus_knot", "procedural",
                                 scenes::MakeProceduralMesh("torus_knot"), "test");
  o.scale = 1.4;
  o.position = {0.3, -0.2, 1.0};
  o.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  scene.objects.push_back(o);
  MeshLibrary meshes;
  meshes.SetSceneMeshes(scene);
  const Mesh& mesh = meshes.Get(scene.objects[0]);
  const SceneRayCaster caster(scene, meshes, {Pose{o.position, o.rotation}});
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  const Eigen::Matrix3d local_from_world = o.rotation.toRotationMatrix().transpose();
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    Ray ray;
    ray.origin = o.position + 4 * RandomUnit(rng);
    ray.direction =
        (o.position + Eigen::Vector3d(u(rng), u(rng), u(rng)) - ray.origin).normalized();
    const RayHit hit = caster.CastObject(ray, 1);
    const Eigen::Vector3d lo = local_from_world * (ray.origin - o.position);
    const Eigen::Vector3d ld = local_from_world * ray.direction;
    const TriangleHit want = NearestTriangleBruteForce(mesh, lo / o.scale, ld / o.scale,
                                                       std::numeric_limits<double>::infinity());
    ASSERT_EQ(hit.object == 1, want.triangle >= 0) << "ray " << i;
    if (want.triangle < 0) continue;
    ++hits;
    ASSERT_EQ(hit.distance, want.t) << "ray " << i;
  }
  EXPECT_GT(hits, 500);
}

}  // namespace
}  // namespace ft::render
