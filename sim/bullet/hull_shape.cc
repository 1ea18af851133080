#include "sim/bullet/hull_shape.h"

#include <algorithm>
#include <array>
#include <utility>

#include "core/error.h"

namespace ft::sim::bullet {
namespace {

constexpr int kLeafSize = 8;
constexpr int kStackSize = 128;

// The largest computed dot product of `d` with a point of the box [lo, hi], in the order of
// btVector3::dot (x + y, then + z).
btScalar Bound(const btVector3& lo, const btVector3& hi, const btVector3& d) {
  const btScalar x = std::max(lo.x() * d.x(), hi.x() * d.x());
  const btScalar y = std::max(lo.y() * d.y(), hi.y() * d.y());
  const btScalar z = std::max(lo.z() * d.z(), hi.z() * d.z());
  return x + y + z;
}

}  // namespace

HullTree::HullTree(std::vector<btVector3> points) : points_(std::move(points)) {
  const int n = static_cast<int>(points_.size());
  order_.resize(n);
  for (int i = 0; i < n; ++i) order_[i] = i;
  // a median split needs at most log2(n / kLeafSize) + 1 levels
  nodes_.reserve(2 * static_cast<std::size_t>(n) / kLeafSize + 1);
  if (n > 0) Build(0, n);
  leaf_points_.reserve(n);
  for (int v : order_) leaf_points_.push_back(points_[v]);
}

void HullTree::Build(int begin, int end) {
  const btVector3* p = points_.data();
  const int self = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  btVector3 lo = p[order_[begin]], hi = lo;
  for (int i = begin + 1; i < end; ++i) {
    lo.setMin(p[order_[i]]);
    hi.setMax(p[order_[i]]);
  }
  nodes_[self].lo = lo;
  nodes_[self].hi = hi;
  if (end - begin <= kLeafSize) {
    nodes_[self].first = begin;
    nodes_[self].count = end - begin;
    return;
  }
  const int axis = (hi - lo).maxAxis();
  const int mid = begin + (end - begin) / 2;
  std::nth_element(
      order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
      [&](int a, int b) { return p[a][axis] < p[b][axis] || (p[a][axis] == p[b][axis] && a < b); });
  Build(begin, mid);
  nodes_[self].first = static_cast<int>(nodes_.size());
  Build(mid, end);
}

int HullTree::SupportIndex(const btVector3& d) const {
  if (nodes_.empty()) return -1;
  btScalar best = -SIMD_INFINITY;
  int index = -1;
  // nodes to visit with their bounds; a node whose bound equals the best may hold an equal
  // vertex of lower index, so only a bound below the best skips one
  std::array<std::pair<int, btScalar>, kStackSize> stack;
  int top = 0;
  stack[top++] = {0, Bound(nodes_[0].lo, nodes_[0].hi, d)};
  while (top > 0) {
    const auto [at, bound] = stack[--top];
    if (bound < best) continue;
    const Node& node = nodes_[at];
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const btScalar dot = leaf_points_[i].dot(d);
        const int v = order_[i];
        if (dot > best || (dot == best && index >= 0 && v < index)) {
          best = dot;
          index = v;
        }
      }
      continue;
    }
    // the child with the larger bound on top
    const int first = at + 1, second = node.first;
    const btScalar b1 = Bound(nodes_[first].lo, nodes_[first].hi, d);
    const btScalar b2 = Bound(nodes_[second].lo, nodes_[second].hi, d);
    FT_CHECK_MSG(top + 2 <= kStackSize, "HullTree::SupportIndex(): stack overflow");
    if (b1 >= b2) {
      stack[top++] = {second, b2};
      stack[top++] = {first, b1};
    } else {
      stack[top++] = {first, b1};
      stack[top++] = {second, b2};
    }
  }
  return index;
}

HullShape::HullShape(std::shared_ptr<const HullTree> tree) : tree_(std::move(tree)) {
  m_shapeType = CUSTOM_POLYHEDRAL_SHAPE_TYPE;
  for (const btVector3& p : tree_->points()) addPoint(p, false);
  recalcLocalAabb();
}

btVector3 HullShape::localGetSupportingVertexWithoutMargin(const btVector3& direction) const {
  // as btConvexHullShape: the direction scaled, the vertex scaled back
  const btVector3 scaled = direction * getLocalScalingNV();
  const int i = tree_->SupportIndex(scaled);
  if (i < 0) {
    return getNumPoints() > 0 ? getUnscaledPoints()[0] * getLocalScalingNV() : btVector3(0, 0, 0);
  }
  return getUnscaledPoints()[i] * getLocalScalingNV();
}

}  // namespace ft::sim::bullet
