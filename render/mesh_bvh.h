#pragma once
// A bounding volume hierarchy over the triangles of a mesh (render/mesh.h), for the exact ray
// casts of render/ray_cast.h. It gives exactly the hit that testing every triangle gives:
// each triangle it reaches is intersected by the same function (IntersectTriangle) with the
// same double corners (the mesh's float positions widened), the nearest t in (0, limit) wins
// and a tie in t goes to the lowest triangle index, as in a loop over the triangles in order.
// Boxes only skip triangles the ray cannot reach: each triangle's box is padded by
// kBvhPad x the mesh's bounding radius, far more than the rounding of a computed hit point
// (its error along the ray is about 1e-16 x the distance / the angle between the ray and the
// triangle's plane). Only a ray within about 1e-10 rad of a triangle's plane can differ, and
// there the reference's own "hit" is rounding noise that may lie anywhere along the ray
// (tests/render/mesh_bvh_test.cc shows both).
#include <Eigen/Core>
#include <limits>
#include <vector>

#include "render/mesh.h"

namespace ft::render {

// Padding of every box, relative to the mesh's bounding radius.
inline constexpr double kBvhPad = 1e-5;

// The nearest triangle along a ray, or triangle == -1.
struct TriangleHit {
  int triangle = -1;  // index into the mesh's triangles (Mesh::indices / 3)
  double t = std::numeric_limits<double>::infinity();  // ray parameter of the hit
};

// The reference: every triangle of `mesh` in order, the nearest hit with 0 < t < limit of
// origin + t * direction (mesh frame; direction need not be unit), ties to the lower index.
TriangleHit NearestTriangleBruteForce(const Mesh& mesh, const Eigen::Vector3d& origin,
                                      const Eigen::Vector3d& direction, double limit);

// Built once per mesh (binned surface-area heuristic, leaves of up to 4 triangles); immutable
// afterwards, so any number of threads may cast through one.
class MeshBvh {
 public:
  explicit MeshBvh(const Mesh& mesh);

  // The same hit as NearestTriangleBruteForce(mesh, origin, direction, limit), bit for bit.
  TriangleHit Nearest(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                      double limit) const;

  int triangle_count() const { return static_cast<int>(triangles_.size()); }
  int node_count() const { return static_cast<int>(nodes_.size()); }
  // The mesh's Mesh::BoundingRadius(), kept.
  double bounding_radius() const { return bounding_radius_; }
  // Corner k (0..2) of mesh triangle `triangle`, as the casts use it.
  const Eigen::Vector3d& Corner(int triangle, int k) const;

 private:
  struct Node {
    Eigen::Vector3d lo, hi;  // padded box of everything below
    int first = 0;           // leaf: first entry of triangles_; inner: index of the second child
    int count = 0;           // leaf: number of triangles (> 0); inner: 0 (first child follows)
    int axis = 0;            // inner: the split axis
  };
  struct Triangle {
    Eigen::Vector3d a, b, c;
    int index = 0;  // in the mesh
  };
  struct Builder;

  std::vector<Node> nodes_;
  std::vector<Triangle> triangles_;  // in leaf order
  std::vector<int> slot_;            // mesh triangle index -> entry of triangles_
  double bounding_radius_ = 0.0;
};

}  // namespace ft::render
