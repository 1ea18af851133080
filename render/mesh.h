#pragma once
// Triangle meshes of the primitive shapes, generated in code, in the shape's local frame at
// unit size (scenes/shape.h: cube edge 1, cylinder diameter 1 and height 1 along local z,
// sphere diameter 1, all centred on the origin). An object's scale and pose are applied by
// its transform. Cubes and mesh shapes are drawn and ray cast (render/ray_cast.h) as these
// triangles. Spheres and cylinders are drawn and ray cast as their exact shapes: their
// tessellated meshes (vertices on the surface) serve only the shadows, and their proxies
// (MakeProxyMesh: the tessellation pushed outwards to contain the shape) carry the renderer's
// ray-cast impostors.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "scenes/scene_spec.h"
#include "scenes/shape.h"

namespace ft::render {

struct Mesh {
  std::vector<Eigen::Vector3f> positions;  // local frame, m at unit size
  std::vector<Eigen::Vector3f> normals;    // unit, one per position (smooth or per face)
  std::vector<std::uint32_t> indices;      // 3 per triangle, counter-clockwise seen from outside

  int vertex_count() const { return static_cast<int>(positions.size()); }
  int triangle_count() const { return static_cast<int>(indices.size() / 3); }
  // Largest distance of a vertex from the local origin (m at unit size).
  double BoundingRadius() const;
};

// Tessellation of the curved shapes (shadows and impostor proxies). The defaults keep a movi-a
// frame around 1-2k triangles. Vertices lie on the exact surface and faces inside it: the
// 320-triangle sphere keeps 96.6% of the sphere's volume (its faces sag inwards by at most ~3%
// of the radius); the 124-triangle cylinder keeps 99.4%.
struct MeshDetail {
  int cylinder_segments = 32;   // around the axis: 4 * segments - 4 triangles
  int sphere_subdivisions = 2;  // icosphere levels: 20 * 4^levels triangles
};

// Cube of edge 1: 24 vertices (flat normals), 12 triangles.
Mesh MakeCubeMesh();
// Cylinder of diameter 1 and height 1 along local z: smooth side, flat caps.
Mesh MakeCylinderMesh(int segments);
// Sphere of diameter 1: a subdivided icosahedron with its vertices on the sphere.
Mesh MakeSphereMesh(int subdivisions);

// The mesh of `shape` at `detail`. Throws ft::InputError on out-of-range detail
// (segments 3..1024, subdivisions 0..6).
Mesh MakeShapeMesh(scenes::Shape shape, const MeshDetail& detail = {});

// The impostor proxy of a sphere or cylinder: its mesh at `detail` scaled about the centre
// so that every face lies outside the exact shape (by a margin of 1e-3 of the size), so the
// proxy's front faces cover every pixel the shape covers. Throws ft::InputError for the
// other shapes.
Mesh MakeProxyMesh(scenes::Shape shape, const MeshDetail& detail = {});

// A scene mesh shape (scenes::MeshShape::mesh) for drawing and ray casting: the same
// triangles, one vertex per triangle corner, each with the area-weighted normal of the faces
// around that vertex that bend less than `crease_degrees` from its own face (smooth curved
// surfaces, sharp edges kept).
Mesh MakeTriangleMesh(const scenes::TriangleMesh& mesh, double crease_degrees = 40.0);

}  // namespace ft::render

namespace ft::render {

class MeshBvh;

// The meshes of every primitive shape at one detail, built once and shared read-only (by the
// renderer, which uploads them, and by the ray caster, which casts through their bounding
// volume hierarchies, render/mesh_bvh.h), and the mesh shapes of the current scene. Immutable
// between SetSceneMeshes() calls, so one library may be used from any number of threads then.
class MeshLibrary {
 public:
  // Scene meshes (and their hierarchies) kept for later scenes, in triangles: past it the
  // least recently used that the current scene does not use are dropped.
  static constexpr std::size_t kCachedTriangles = std::size_t{1} << 20;

  explicit MeshLibrary(const MeshDetail& detail = {});
  ~MeshLibrary();
  MeshLibrary(const MeshLibrary&) = delete;
  MeshLibrary& operator=(const MeshLibrary&) = delete;

  // The mesh of a primitive shape; throws ft::InputError for Shape::kMesh.
  const Mesh& Get(scenes::Shape shape) const;
  // The impostor proxy of a sphere or cylinder (MakeProxyMesh); ft::InputError otherwise.
  const Mesh& Proxy(scenes::Shape shape) const;
  // The mesh of an object: its primitive's, or for Shape::kMesh the scene mesh registered by
  // SetSceneMeshes() (ft::InputError if it was not).
  const Mesh& Get(const scenes::ObjectSpec& object) const;
  // The bounding volume hierarchy of Get(object).
  const MeshBvh& Bvh(const scenes::ObjectSpec& object) const;
  const MeshDetail& detail() const { return detail_; }

  // Registers the mesh shapes of `scene`'s objects (replacing the previous scene's), in
  // order of first use. A mesh shape seen in an earlier scene (the same scenes::MeshShape)
  // is not built again while it stays cached (kCachedTriangles). Not thread-safe: a library
  // with scene meshes belongs to one worker.
  void SetSceneMeshes(const scenes::SceneSpec& scene);
  // The registered scene meshes, and the index of an object's mesh among them (-1 for
  // primitives).
  const std::vector<const Mesh*>& scene_meshes() const { return scene_meshes_; }
  int SceneMeshIndex(const scenes::ObjectSpec& object) const;

 private:
  struct Cached;

  MeshDetail detail_;
  std::vector<Mesh> meshes_;                          // indexed by scenes::Shape
  std::vector<Mesh> proxies_;                         // indexed by scenes::Shape (empty for cubes)
  std::vector<std::unique_ptr<const MeshBvh>> bvhs_;  // of meshes_
  std::vector<std::unique_ptr<Cached>> cache_;        // scene meshes, built once each
  std::uint64_t scenes_seen_ = 0;
  std::vector<const Cached*> scene_;  // the current scene's, in order of first use
  std::vector<const Mesh*> scene_meshes_;
};

}  // namespace ft::render
