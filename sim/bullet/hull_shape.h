#pragma once
// A Bullet convex hull whose support queries find the same vertex as btConvexHullShape's
// scan of every vertex, in time that grows with the logarithm of the vertex count: the
// collision test asks for a support vertex many times per contact and step, and a hull of
// tens of thousands of vertices (a finely tessellated user mesh) made each query a scan.
//
// The vertices are held in a tree of axis-aligned boxes. A box's bound on the dot product of
// its vertices with the query direction is evaluated with the same floating-point operations
// in the same order as a vertex's dot product (x, y, z products, summed left to right), with
// each product replaced by the larger of the box's two corners': rounding is monotonic, so no
// vertex's computed dot product exceeds its box's computed bound, and a box whose bound is
// below the best dot product found is skipped exactly. The answer is the vertex with the
// largest computed dot product, the lowest index among equal ones: the scan's.
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

namespace ft::sim::bullet {

// The vertices of a hull and their tree, built once and shared by every HullShape of them
// (immutable, so shapes of any number of worlds may use one).
class HullTree {
 public:
  explicit HullTree(std::vector<btVector3> points);

  // The index into points() of the vertex with the largest computed dot product with
  // `direction`, the lowest index among equal ones; -1 without vertices or when every dot
  // product is NaN.
  int SupportIndex(const btVector3& direction) const;
  const std::vector<btVector3>& points() const { return points_; }

 private:
  struct Node {
    btVector3 lo, hi;  // box of the vertices below
    int first = 0;     // leaf: first entry of order_; inner: index of the second child
    int count = 0;     // leaf: number of vertices; inner: 0 (the first child follows)
  };
  void Build(int begin, int end);

  std::vector<btVector3> points_;
  std::vector<Node> nodes_;
  std::vector<int> order_;              // vertex indices, in leaf order
  std::vector<btVector3> leaf_points_;  // the vertices, in leaf order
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
