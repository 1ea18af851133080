#pragma once
// A Bullet convex hull whose support queries find the same vertex as btConvexHullShape's
// scan of every vertex, in time that hardly grows with the vertex count: the collision test
// asks for a support vertex many times per contact and step, and a hull of tens of thousands
// of vertices (a finely tessellated user mesh) made each query a scan.
//
// The answer is the vertex with the largest computed dot product with the query direction
// (x, y, z products summed left to right, as btVector3::dot), the lowest index among equal
// ones: the scan's. Two exact ways to it:
//  * A tree of axis-aligned boxes. A box's bound is evaluated with the same floating-point
//    operations in the same order as a vertex's dot product, with each product replaced by the
//    larger of the box's two corners': rounding is monotonic, so no vertex's computed dot
//    product exceeds its box's computed bound, and a box whose bound is below the best dot
//    product found is skipped exactly. Near the answer many boxes reach above it, so a query
//    still visits thousands of the vertices of a fine sphere.
//  * A walk on the hull's surface, given its faces. On a convex polytope, the vertices whose
//    dot product with d is at least t are connected by the edges of any triangulation of its
//    surface, for every t (an edge path rises from any vertex to the top). From a start near
//    the answer (the top of the nearest of a map of directions), the walk climbs to a vertex
//    v none of whose neighbours is higher, then visits every vertex connected to v through
//    vertices of computed dot product at least m - margin (m: v's). The margin exceeds the
//    rounding error of any dot product many times over, so the visited vertices hold every
//    vertex whose computed dot product can reach m, the answer among them. The faces are
//    checked once: a surface that is not closed, connected and convex to within a
//    millionth of the margin is not walked (HullSurface), and the tree answers instead.
#include <btBulletDynamicsCommon.h>

#include <array>
#include <memory>
#include <vector>

namespace ft::sim::bullet {

// The edges of a hull's triangulated surface, for walks on it; made only for a surface that is
// closed (every edge in two faces, once each way), connected, holds every vertex, and is convex:
// no vertex next to a face lies above its plane by more than 1e-12 of the largest
// |coordinate| (faces of no area say nothing). A positive uniform scale of the points keeps
// all of that, so one surface serves every scale of a mesh.
class HullSurface {
 public:
  // The surface of `faces` (indices into `points`, wound outward), or null when it is not one
  // the walk may take.
  static std::shared_ptr<const HullSurface> Check(const std::vector<btVector3>& points,
                                                  const std::vector<std::array<int, 3>>& faces);
  int vertices() const { return static_cast<int>(offsets_.size()) - 1; }
  // The neighbours of vertex v: [begin(v), end(v)).
  const int* begin(int v) const { return neighbours_.data() + offsets_[v]; }
  const int* end(int v) const { return neighbours_.data() + offsets_[v + 1]; }
  // A vertex near the top in direction `d` (of the points it was checked with, or of any
  // positive scale of them), from a map of directions to tops; 0 for the zero direction.
  int Start(const btVector3& d) const;
  // From `start`, to the neighbour of largest computed dot product with `d` while one is
  // larger: the vertex it stops at, and its dot product in `*top_dot`.
  int Climb(const std::vector<btVector3>& points, const btVector3& d, int start,
            btScalar* top_dot) const;

 private:
  HullSurface() = default;
  std::vector<int> offsets_;
  std::vector<int> neighbours_;
  int cells_ = 0;            // the cube map's cells per face edge
  std::vector<int> starts_;  // the top of each cell's centre direction
};

// The vertices of a hull and their tree, built once and shared by every HullShape of them
// (immutable, so shapes of any number of worlds may use one).
class HullTree {
 public:
  // `surface`: the hull's surface over these points (HullSurface::Check), or null.
  explicit HullTree(std::vector<btVector3> points,
                    std::shared_ptr<const HullSurface> surface = nullptr);

  // The index into points() of the vertex with the largest computed dot product with
  // `direction`, the lowest index among equal ones; -1 without vertices or when every dot
  // product is NaN. `hint` (a vertex index, or -1) is where a walk may start: the answer does
  // not depend on it.
  int SupportIndex(const btVector3& direction, int hint = -1) const;
  const std::vector<btVector3>& points() const { return points_; }
  // Whether SupportIndex walks the surface, or searches the tree.
  bool walks() const { return surface_ != nullptr; }

 private:
  struct Node {
    btVector3 lo, hi;  // box of the vertices below
    int first = 0;     // leaf: first entry of order_; inner: index of the second child
    int count = 0;     // leaf: number of vertices; inner: 0 (the first child follows)
  };
  void Build(int begin, int end);
  int TreeSupport(const btVector3& d) const;
  int Walk(const btVector3& d, int start) const;

  std::vector<btVector3> points_;
  std::vector<Node> nodes_;
  std::vector<int> order_;              // vertex indices, in leaf order
  std::vector<btVector3> leaf_points_;  // the vertices, in leaf order
  std::shared_ptr<const HullSurface> surface_;
  btScalar extent_ = 0;  // the largest |coordinate| of a vertex
};

class HullShape : public btConvexHullShape {
 public:
  BT_DECLARE_ALIGNED_ALLOCATOR();

  // The hull of `tree`'s points (local frame, m), added in order. Its shape type is
  // CUSTOM_POLYHEDRAL_SHAPE_TYPE, so Bullet's collision tests take its support through the
  // virtual call below, as for any polyhedral convex shape; margin, bounding box and every
  // other query are btConvexHullShape's.
  explicit HullShape(std::shared_ptr<const HullTree> tree);

  // The vertex btConvexHullShape's scan returns for `direction`, without the margin.
  btVector3 localGetSupportingVertexWithoutMargin(const btVector3& direction) const override;

 private:
  std::shared_ptr<const HullTree> tree_;
};

}  // namespace ft::sim::bullet
