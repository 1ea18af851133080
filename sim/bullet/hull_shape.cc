#include "sim/bullet/hull_shape.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "core/error.h"

namespace ft::sim::bullet {
namespace {

constexpr int kLeafSize = 8;
constexpr int kStackSize = 128;
// The walk's margin, relative to extent * (|dx| + |dy| + |dz|), which bounds every |dot
// product|: a computed dot product is within 3.4e-16 of that of its exact one.
constexpr btScalar kWalkMargin = 1e-6;
// How far (relative to the extent) a vertex may lie above the plane of a face it shares a
// vertex with for the surface to count as convex.
constexpr btScalar kConvexTolerance = 1e-12;

// The largest computed dot product of `d` with a point of the box [lo, hi], in the order of
// btVector3::dot (x + y, then + z).
btScalar Bound(const btVector3& lo, const btVector3& hi, const btVector3& d) {
  const btScalar x = std::max(lo.x() * d.x(), hi.x() * d.x());
  const btScalar y = std::max(lo.y() * d.y(), hi.y() * d.y());
  const btScalar z = std::max(lo.z() * d.z(), hi.z() * d.z());
  return x + y + z;
}

// The cube map of directions the walk's starts are kept on: the face of the largest |component|
// (the lowest axis among equal ones) and its sign, and a cells x cells grid of the other two
// components over it. -1 for the zero direction.
int CubeCell(const btVector3& d, int cells) {
  const btScalar ax = std::fabs(d.x()), ay = std::fabs(d.y()), az = std::fabs(d.z());
  const int axis = ax >= ay && ax >= az ? 0 : (ay >= az ? 1 : 2);
  const btScalar major = std::fabs(d[axis]);
  if (!(major > 0) || !std::isfinite(major)) return -1;
  const int face = 2 * axis + (d[axis] < 0 ? 1 : 0);
  auto cell = [&](btScalar c) {
    const btScalar t = (c / major + 1) * btScalar(0.5) * cells;  // in [0, cells]
    return std::clamp(static_cast<int>(t), 0, cells - 1);
  };
  return (face * cells + cell(d[(axis + 1) % 3])) * cells + cell(d[(axis + 2) % 3]);
}

// The direction through the centre of cube-map cell `index`.
btVector3 CubeCellCentre(int index, int cells) {
  const int j = index % cells, i = (index / cells) % cells, face = index / (cells * cells);
  const int axis = face / 2;
  btVector3 d;
  d[axis] = face % 2 ? -1 : 1;
  d[(axis + 1) % 3] = (i + btScalar(0.5)) / cells * 2 - 1;
  d[(axis + 2) % 3] = (j + btScalar(0.5)) / cells * 2 - 1;
  return d;
}

}  // namespace

// From `start`, to a neighbour of larger computed dot product with `d` while there is one (the
// largest among them); returns the vertex where it stops and its dot product in `*top_dot`.
int HullSurface::Climb(const std::vector<btVector3>& points, const btVector3& d, int start,
                       btScalar* top_dot) const {
  int top = start;
  btScalar m = points[top].dot(d);
  for (int from = -1; from != top;) {
    from = top;
    for (const int* w = begin(from); w != end(from); ++w) {
      const btScalar dot = points[*w].dot(d);
      if (dot > m) {
        m = dot;
        top = *w;
      }
    }
  }
  *top_dot = m;
  return top;
}

int HullSurface::Start(const btVector3& d) const {
  const int cell = CubeCell(d, cells_);
  return cell < 0 ? 0 : starts_[cell];
}

std::shared_ptr<const HullSurface> HullSurface::Check(
    const std::vector<btVector3>& points, const std::vector<std::array<int, 3>>& faces) {
  const int n = static_cast<int>(points.size());
  if (n == 0 || faces.empty()) return nullptr;
  // closed: every directed edge once, and its reverse too
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * faces.size());
  for (const auto& f : faces) {
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      if (a < 0 || a >= n || b < 0 || b >= n || a == b) return nullptr;
      edges.emplace_back(a, b);
    }
  }
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return nullptr;
  for (const auto& [a, b] : edges) {
    if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(b, a))) return nullptr;
  }
  std::shared_ptr<HullSurface> surface(new HullSurface());
  surface->offsets_.assign(n + 1, 0);
  for (const auto& [a, b] : edges) ++surface->offsets_[a + 1];
  for (int v = 0; v < n; ++v) surface->offsets_[v + 1] += surface->offsets_[v];
  surface->neighbours_.reserve(edges.size());
  for (const auto& [a, b] : edges) surface->neighbours_.push_back(b);  // sorted by a
  // connected, with every vertex on the surface
  std::vector<char> seen(n, 0);
  std::vector<int> queue = {0};
  seen[0] = 1;
  for (std::size_t i = 0; i < queue.size(); ++i) {
    for (const int* w = surface->begin(queue[i]); w != surface->end(queue[i]); ++w) {
      if (!seen[*w]) {
        seen[*w] = 1;
        queue.push_back(*w);
      }
    }
  }
  if (static_cast<int>(queue.size()) != n) return nullptr;
  // convex
  btScalar extent = 0;
  for (const btVector3& p : points) {
    extent = std::max({extent, std::fabs(p.x()), std::fabs(p.y()), std::fabs(p.z())});
  }
  const btScalar tolerance = kConvexTolerance * extent;
  for (const auto& f : faces) {
    const btVector3& a = points[f[0]];
    btVector3 normal = (points[f[1]] - a).cross(points[f[2]] - a);
    const btScalar length = normal.length();
    if (!(length > 1e-12 * extent * extent)) continue;
    normal /= length;
    for (int corner : f) {
      for (const int* w = surface->begin(corner); w != surface->end(corner); ++w) {
        if ((points[*w] - a).dot(normal) > tolerance) return nullptr;
      }
    }
  }
  // the walk's starts: the top of each cube-map cell's centre direction, about one cell per
  // vertex spacing of a round hull (a cell spans 90 / cells degrees), each climbed to from the
  // previous cell's
  surface->cells_ = std::clamp(static_cast<int>(std::ceil(0.45 * std::sqrt(n))), 1, 128);
  const int count = 6 * surface->cells_ * surface->cells_;
  surface->starts_.resize(count);
  int top = 0;
  btScalar unused;
  for (int c = 0; c < count; ++c) {
    top = surface->Climb(points, CubeCellCentre(c, surface->cells_), top, &unused);
    surface->starts_[c] = top;
  }
  return surface;
}

HullTree::HullTree(std::vector<btVector3> points, std::shared_ptr<const HullSurface> surface)
    : points_(std::move(points)), surface_(std::move(surface)) {
  const int n = static_cast<int>(points_.size());
  FT_CHECK_MSG(surface_ == nullptr || surface_->vertices() == n,
               "HullTree: the surface is of another vertex count");
  order_.resize(n);
  for (int i = 0; i < n; ++i) order_[i] = i;
  // a median split needs at most log2(n / kLeafSize) + 1 levels
  nodes_.reserve(2 * static_cast<std::size_t>(n) / kLeafSize + 1);
  if (n > 0) Build(0, n);
  leaf_points_.reserve(n);
  for (int v : order_) leaf_points_.push_back(points_[v]);
  for (const btVector3& p : points_) {
    extent_ = std::max({extent_, std::fabs(p.x()), std::fabs(p.y()), std::fabs(p.z())});
  }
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

int HullTree::SupportIndex(const btVector3& d, int hint) const {
  if (nodes_.empty()) return -1;
  // every dot product with the zero direction is zero: the first vertex
  if (d.x() == 0 && d.y() == 0 && d.z() == 0 && std::isfinite(extent_)) return 0;
  // the walk's margin needs finite products that do not underflow
  const btScalar scale = extent_ * (std::fabs(d.x()) + std::fabs(d.y()) + std::fabs(d.z()));
  if (!walks() || !(scale > 1e-250 && scale < 1e250)) return TreeSupport(d);
  const bool hinted = hint >= 0 && hint < static_cast<int>(points_.size());
  return Walk(d, hinted ? hint : surface_->Start(d));
}

int HullTree::Walk(const btVector3& d, int start) const {
  btScalar m;
  const int top = surface_->Climb(points_, d, start, &m);
  if (std::isnan(m)) return TreeSupport(d);
  // every vertex connected to the top through vertices at least m - margin
  const btScalar floor =
      m - kWalkMargin * extent_ * (std::fabs(d.x()) + std::fabs(d.y()) + std::fabs(d.z()));
  // a vertex is visited in this query when its mark is this query's number
  thread_local std::vector<unsigned> mark;
  thread_local unsigned query = 0;
  if (mark.size() < points_.size()) mark.resize(points_.size(), 0);
  if (++query == 0) {
    std::fill(mark.begin(), mark.end(), 0);
    query = 1;
  }
  thread_local std::vector<int> visited;
  visited.assign(1, top);
  mark[top] = query;
  int index = top;
  btScalar best = m;
  for (std::size_t i = 0; i < visited.size(); ++i) {
    const int u = visited[i];
    for (const int* it = surface_->begin(u); it != surface_->end(u); ++it) {
      const int w = *it;
      if (mark[w] == query) continue;
      const btScalar dot = points_[w].dot(d);
      if (!(dot >= floor)) continue;
      mark[w] = query;
      visited.push_back(w);
      if (dot > best || (dot == best && w < index)) {
        best = dot;
        index = w;
      }
    }
  }
  return index;
}

int HullTree::TreeSupport(const btVector3& d) const {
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
