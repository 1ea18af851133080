#include "scenes/overlap.h"

#include <array>

namespace ft::scenes {
namespace {

using Vec3 = Eigen::Vector3d;

// (a x b) x a: the component of b perpendicular to a, scaled, in the plane of a and b.
Vec3 TripleCross(const Vec3& a, const Vec3& b) { return a.cross(b).cross(a); }

// A GJK simplex of 1-4 points; pts[n-1] is the most recently added point.
struct Simplex {
  std::array<Vec3, 4> pts;
  int n = 0;
  void Set(std::initializer_list<Vec3> list) {
    n = 0;
    for (const auto& p : list) pts[n++] = p;
  }
};

constexpr double kTiny = 1e-18;

// Reduces the simplex to the feature nearest the origin and picks the next search direction.
// Returns true if the origin is enclosed (or lies on the simplex).
bool UpdateSimplex(Simplex& s, Vec3& dir);

bool LineCase(Simplex& s, Vec3& dir, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a, ao = -a;
  if (ab.dot(ao) > 0) {
    s.Set({b, a});
    dir = TripleCross(ab, ao);
    if (dir.squaredNorm() < kTiny * ab.squaredNorm()) return true;  // origin on the segment
  } else {
    s.Set({a});
    dir = ao;
  }
  return false;
}

bool TriangleCase(Simplex& s, Vec3& dir, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ao = -a;
  const Vec3 abc = ab.cross(ac);
  if (abc.cross(ac).dot(ao) > 0) {
    if (ac.dot(ao) > 0) {
      s.Set({c, a});
      dir = TripleCross(ac, ao);
      if (dir.squaredNorm() < kTiny * ac.squaredNorm()) return true;
      return false;
    }
    return LineCase(s, dir, a, b);
  }
  if (ab.cross(abc).dot(ao) > 0) return LineCase(s, dir, a, b);
  const double side = abc.dot(ao);
  if (std::abs(side) <= 1e-14 * abc.norm()) return true;  // origin in the triangle's plane
  if (side > 0) {
    s.Set({c, b, a});
    dir = abc;
  } else {
    s.Set({b, c, a});
    dir = -abc;
  }
  return false;
}

bool UpdateSimplex(Simplex& s, Vec3& dir) {
  switch (s.n) {
    case 2:
      return LineCase(s, dir, s.pts[1], s.pts[0]);
    case 3:
      return TriangleCase(s, dir, s.pts[2], s.pts[1], s.pts[0]);
    case 4: {
      const Vec3 a = s.pts[3], b = s.pts[2], c = s.pts[1], d = s.pts[0];
      const Vec3 ab = b - a, ac = c - a, ad = d - a, ao = -a;
      if (ab.cross(ac).dot(ao) > 0) return TriangleCase(s, dir, a, b, c);
      if (ac.cross(ad).dot(ao) > 0) return TriangleCase(s, dir, a, c, d);
      if (ad.cross(ab).dot(ao) > 0) return TriangleCase(s, dir, a, d, b);
      return true;
    }
    default:
      return false;
  }
}

}  // namespace

Vec3 WorldSupport(const PosedShape& s, const Vec3& dir) {
  const Eigen::Matrix3d r = s.rotation.normalized().toRotationMatrix();
  const Vec3 local_dir = r.transpose() * dir;
  const Vec3 local = s.shape == Shape::kMesh ? MeshSupport(s.mesh->hull, s.scale, local_dir)
                                             : LocalSupport(s.shape, s.scale, local_dir);
  return s.position + r * local;
}

bool ShapesOverlap(const PosedShape& a, const PosedShape& b) {
  // support of the Minkowski difference A - B
  // "-> Vec3": the difference of two temporaries must be evaluated before they go away (an
  // Eigen expression returned by value would refer to them after the return)
  auto support = [&](const Vec3& d) -> Vec3 { return WorldSupport(a, d) - WorldSupport(b, -d); };
  Vec3 dir = b.position - a.position;
  if (dir.squaredNorm() < kTiny) dir = Vec3::UnitX();
  Simplex s;
  s.Set({support(dir)});
  dir = -s.pts[0];
  if (dir.squaredNorm() < kTiny) return true;
  for (int iter = 0; iter < 128; ++iter) {
    const Vec3 p = support(dir);
    if (p.dot(dir) < 0) return false;  // a separating direction exists
    s.pts[s.n++] = p;
    if (UpdateSimplex(s, dir)) return true;
    if (dir.squaredNorm() < kTiny) return true;
  }
  return true;  // no separating axis found: treat as touching (conservative for placement)
}

}  // namespace ft::scenes
