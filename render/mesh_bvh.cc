#include "render/mesh_bvh.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"
#include "render/ray_cast.h"

namespace ft::render {
namespace {

constexpr int kLeafSize = 4;
constexpr int kBins = 16;
// below this depth the builder splits by the surface-area heuristic, from it by the median,
// so no tree is deeper than kSahDepth + log2(triangles) (the traversal's stack)
constexpr int kSahDepth = 40;
constexpr int kStackSize = 128;

// Keeps the hit `s` of triangle `index` in *best when it is nearer, or as near and of a lower
// index: the rule of a loop over the triangles in order that keeps a strictly nearer hit.
inline void Keep(double s, int index, TriangleHit* best) {
  if (!(s > 0.0)) return;
  if (s < best->t || (s == best->t && best->triangle >= 0 && index < best->triangle)) {
    best->t = s;
    best->triangle = index;
  }
}

Eigen::Vector3d MeshCorner(const Mesh& mesh, int triangle, int k) {
  return mesh.positions[mesh.indices[3 * static_cast<std::size_t>(triangle) + k]].cast<double>();
}

struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  void Grow(const Box& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  void Grow(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  double HalfArea() const {
    if (!(lo.x() <= hi.x())) return 0.0;
    const Eigen::Vector3d e = hi - lo;
    return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
  }
};

}  // namespace

TriangleHit NearestTriangleBruteForce(const Mesh& mesh, const Eigen::Vector3d& origin,
                                      const Eigen::Vector3d& direction, double limit) {
  TriangleHit best;
  best.t = limit;
  for (int tri = 0; tri < mesh.triangle_count(); ++tri) {
    Keep(IntersectTriangle(origin, direction, MeshCorner(mesh, tri, 0), MeshCorner(mesh, tri, 1),
                           MeshCorner(mesh, tri, 2)),
         tri, &best);
  }
  if (best.triangle < 0) best.t = std::numeric_limits<double>::infinity();
  return best;
}

// The recursive build over a range of `order` (triangle indices), appending nodes depth first
// (an inner node's first child right after it).
struct MeshBvh::Builder {
  std::vector<Box> boxes;  // padded, per mesh triangle
  std::vector<Eigen::Vector3d> centroids;
  std::vector<int> order;
  std::vector<Node>* nodes = nullptr;

  // The split point of order[begin, end) on `axis` by the binned surface-area heuristic, or
  // `begin` when no split separates the centroids.
  int SahSplit(int begin, int end, int axis, double cmin, double extent) {
    std::array<Box, kBins> bins;
    std::array<int, kBins> counts{};
    const auto bin = [&](int tri) {
      const int b = static_cast<int>((centroids[tri][axis] - cmin) * (kBins / extent));
      return std::clamp(b, 0, kBins - 1);
    };
    for (int i = begin; i < end; ++i) {
      const int b = bin(order[i]);
      bins[b].Grow(boxes[order[i]]);
      ++counts[b];
    }
    // cost of each split after bin k: area x count on either side
    std::array<double, kBins> left_cost{};
    Box acc;
    int n = 0;
    for (int k = 0; k < kBins - 1; ++k) {
      acc.Grow(bins[k]);
      n += counts[k];
      left_cost[k] = acc.HalfArea() * n;
    }
    acc = Box();
    n = 0;
    int best_k = -1;
    double best_cost = std::numeric_limits<double>::infinity();
    for (int k = kBins - 1; k > 0; --k) {
      acc.Grow(bins[k]);
      n += counts[k];
      const int left = end - begin - n;
      if (left == 0 || n == 0) continue;
      const double cost = left_cost[k - 1] + acc.HalfArea() * n;
      if (cost < best_cost) {
        best_cost = cost;
        best_k = k - 1;
      }
    }
    if (best_k < 0) return begin;
    return static_cast<int>(std::partition(order.begin() + begin, order.begin() + end,
                                           [&](int tri) { return bin(tri) <= best_k; }) -
                            order.begin());
  }

  void Build(int begin, int end, int depth) {
    const int self = static_cast<int>(nodes->size());
    nodes->emplace_back();
    Box box, cbox;
    for (int i = begin; i < end; ++i) {
      box.Grow(boxes[order[i]]);
      cbox.Grow(centroids[order[i]]);
    }
    (*nodes)[self].lo = box.lo;
    (*nodes)[self].hi = box.hi;
    if (end - begin <= kLeafSize) {
      (*nodes)[self].first = begin;
      (*nodes)[self].count = end - begin;
      return;
    }
    int axis = 0;
    const Eigen::Vector3d extent = cbox.hi - cbox.lo;
    extent.maxCoeff(&axis);
    int mid = begin;
    if (depth < kSahDepth && extent[axis] > 0.0) {
      mid = SahSplit(begin, end, axis, cbox.lo[axis], extent[axis]);
    }
    if (mid == begin || mid == end) {
      // the median by centroid (index order among equal centroids)
      mid = begin + (end - begin) / 2;
      std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                       [&](int x, int y) {
                         return centroids[x][axis] < centroids[y][axis] ||
                                (centroids[x][axis] == centroids[y][axis] && x < y);
                       });
    }
    (*nodes)[self].axis = axis;
    Build(begin, mid, depth + 1);
    (*nodes)[self].first = static_cast<int>(nodes->size());
    Build(mid, end, depth + 1);
  }
};

MeshBvh::MeshBvh(const Mesh& mesh) : bounding_radius_(mesh.BoundingRadius()) {
  const int n = mesh.triangle_count();
  if (n == 0) return;
  const double radius = bounding_radius_;
  const double pad = kBvhPad * (radius > 0.0 ? radius : 1.0);
  Builder b;
  b.nodes = &nodes_;
  b.boxes.resize(n);
  b.centroids.resize(n);
  b.order.resize(n);
  for (int tri = 0; tri < n; ++tri) {
    Box box;
    for (int k = 0; k < 3; ++k) box.Grow(MeshCorner(mesh, tri, k));
    b.centroids[tri] = 0.5 * (box.lo + box.hi);
    box.lo.array() -= pad;
    box.hi.array() += pad;
    b.boxes[tri] = box;
    b.order[tri] = tri;
  }
  nodes_.reserve(2 * static_cast<std::size_t>(n) / kLeafSize + 1);
  b.Build(0, n, 0);
  triangles_.resize(n);
  slot_.resize(n);
  for (int i = 0; i < n; ++i) {
    const int tri = b.order[i];
    triangles_[i] = {MeshCorner(mesh, tri, 0), MeshCorner(mesh, tri, 1), MeshCorner(mesh, tri, 2),
                     tri};
    slot_[tri] = i;
  }
}

const Eigen::Vector3d& MeshBvh::Corner(int triangle, int k) const {
  FT_CHECK_MSG(triangle >= 0 && triangle < triangle_count() && k >= 0 && k < 3,
               "MeshBvh::Corner(): no corner " << k << " of triangle " << triangle);
  const Triangle& t = triangles_[slot_[triangle]];
  return k == 0 ? t.a : k == 1 ? t.b : t.c;
}

TriangleHit MeshBvh::Nearest(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                             double limit) const {
  TriangleHit best;
  best.t = limit;
  if (nodes_.empty()) return {};
  // per axis: the inverse direction, or none where the ray runs parallel to the slabs
  Eigen::Vector3d inv;
  std::array<bool, 3> parallel{};
  for (int k = 0; k < 3; ++k) {
    parallel[k] = std::abs(direction[k]) < 1e-200;
    inv[k] = parallel[k] ? 0.0 : 1.0 / direction[k];
  }
  std::array<int, kStackSize> stack;
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    // the ray's parameter interval inside the node's box, met against (0, best.t]
    double enter = 0.0, leave = best.t;
    bool inside = true;
    for (int k = 0; k < 3 && inside; ++k) {
      if (parallel[k]) {
        inside = origin[k] >= node.lo[k] && origin[k] <= node.hi[k];
        continue;
      }
      double t0 = (node.lo[k] - origin[k]) * inv[k], t1 = (node.hi[k] - origin[k]) * inv[k];
      if (t0 > t1) std::swap(t0, t1);
      enter = std::max(enter, t0);
      leave = std::min(leave, t1);
      inside = enter <= leave;
    }
    if (!inside) continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const Triangle& t = triangles_[i];
        Keep(IntersectTriangle(origin, direction, t.a, t.b, t.c), t.index, &best);
      }
      continue;
    }
    // the nearer child on top
    const int first = static_cast<int>(&node - nodes_.data()) + 1, second = node.first;
    FT_CHECK_MSG(top + 2 <= kStackSize, "MeshBvh::Nearest(): traversal stack overflow");
    const bool first_nearer = direction[node.axis] >= 0.0;
    stack[top++] = first_nearer ? second : first;
    stack[top++] = first_nearer ? first : second;
  }
  if (best.triangle < 0) return {};
  return best;
}

}  // namespace ft::render
