#include "scenes/procedural_meshes.h"

#include <cmath>
#include <functional>

#include "core/error.h"

namespace ft::scenes {
namespace {

using Vec3 = Eigen::Vector3d;

// A tube swept along a closed curve: ring k of `rings` around curve point c(s_k), with the
// ring's frame (n, b) from the curve; triangles wound outward.
TriangleMesh SweepClosedTube(const std::function<void(double, Vec3*, Vec3*, Vec3*)>& frame,
                             double tube_radius, int segments, int tube_segments) {
  TriangleMesh m;
  for (int i = 0; i < segments; ++i) {
    Vec3 c, n, b;
    frame(2 * M_PI * i / segments, &c, &n, &b);
    for (int j = 0; j < tube_segments; ++j) {
      const double a = 2 * M_PI * j / tube_segments;
      m.vertices.push_back(c + tube_radius * (std::cos(a) * n + std::sin(a) * b));
    }
  }
  for (int i = 0; i < segments; ++i) {
    const int i1 = (i + 1) % segments;
    for (int j = 0; j < tube_segments; ++j) {
      const int j1 = (j + 1) % tube_segments;
      const int a = i * tube_segments + j, b = i1 * tube_segments + j;
      const int c = i1 * tube_segments + j1, d = i * tube_segments + j1;
      m.triangles.emplace_back(a, b, c);
      m.triangles.emplace_back(a, c, d);
    }
  }
  // orient outward: a tube is closed, so a negative total volume means inward winding
  if (ComputeMassProperties(m).volume < 0) {
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  }
  return m;
}

// A solid of revolution about z from a profile of (r, z) points running from the bottom
// axis point to the top axis point (r = 0 at both ends).
TriangleMesh Revolve(const std::vector<Eigen::Vector2d>& profile, int segments) {
  TriangleMesh m;
  const int p = static_cast<int>(profile.size());
  m.vertices.push_back(Vec3(0, 0, profile.front().y()));  // 0: bottom pole
  for (int k = 1; k + 1 < p; ++k) {
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * M_PI * s / segments;
      m.vertices.push_back(
          Vec3(profile[k].x() * std::cos(a), profile[k].x() * std::sin(a), profile[k].y()));
    }
  }
  const int top = static_cast<int>(m.vertices.size());
  m.vertices.push_back(Vec3(0, 0, profile.back().y()));
  auto ring = [&](int k, int s) { return 1 + (k - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    m.triangles.emplace_back(0, ring(1, s + 1), ring(1, s));
    for (int k = 1; k + 2 < p; ++k) {
      m.triangles.emplace_back(ring(k, s), ring(k, s + 1), ring(k + 1, s + 1));
      m.triangles.emplace_back(ring(k, s), ring(k + 1, s + 1), ring(k + 1, s));
    }
    m.triangles.emplace_back(top, ring(p - 2, s), ring(p - 2, s + 1));
  }
  return m;
}

}  // namespace

TriangleMesh MakeCone(double radius, double height, int segments) {
  return Revolve({{0, 0}, {radius, 0}, {0, height}}, segments);
}

TriangleMesh MakeCapsule(double radius, double cylinder_length, int segments, int rings) {
  std::vector<Eigen::Vector2d> profile;
  const double h = 0.5 * cylinder_length;
  for (int k = 0; k <= rings; ++k) {  // bottom hemisphere, pole to equator
    const double a = -0.5 * M_PI + 0.5 * M_PI * k / rings;
    profile.emplace_back(radius * std::cos(a), -h + radius * std::sin(a));
  }
  for (int k = 0; k <= rings; ++k) {  // top hemisphere, equator to pole
    const double a = 0.5 * M_PI * k / rings;
    profile.emplace_back(radius * std::cos(a), h + radius * std::sin(a));
  }
  profile.front().x() = 0;
  profile.back().x() = 0;
  return Revolve(profile, segments);
}

TriangleMesh MakeTorus(double major_radius, double minor_radius, int major_segments,
                       int minor_segments) {
  return SweepClosedTube(
      [&](double s, Vec3* c, Vec3* n, Vec3* b) {
        *c = major_radius * Vec3(std::cos(s), std::sin(s), 0);
        *n = Vec3(std::cos(s), std::sin(s), 0);
        *b = Vec3::UnitZ();
      },
      minor_radius, major_segments, minor_segments);
}

TriangleMesh MakeTorusKnot(int p, int q, double radius, double tube_radius, int segments,
                           int tube_segments) {
  auto curve = [=](double s) {
    const double r = radius * (0.6 + 0.4 * std::cos(q * s));
    return Vec3(r * std::cos(p * s), r * std::sin(p * s), 0.4 * radius * std::sin(q * s));
  };
  return SweepClosedTube(
      [&](double s, Vec3* c, Vec3* n, Vec3* b) {
        // Frenet-like frame from the tangent and the direction to the centre line's axis
        const double e = 1e-4;
        *c = curve(s);
        const Vec3 t = (curve(s + e) - curve(s - e)).normalized();
        Vec3 outward(c->x(), c->y(), 0);
        outward = (outward - outward.dot(t) * t).normalized();
        *n = outward;
        *b = t.cross(outward).normalized();
      },
      tube_radius, segments, tube_segments);
}

TriangleMesh MakeGear(int teeth, double root_radius, double tip_radius, double thickness) {
  // the outline: per tooth, root arc, rising flank, tip arc, falling flank (4 points)
  std::vector<Eigen::Vector2d> outline;
  for (int k = 0; k < teeth; ++k) {
    const double a0 = 2 * M_PI * k / teeth, step = 2 * M_PI / teeth;
    const double angles[4] = {a0, a0 + 0.3 * step, a0 + 0.5 * step, a0 + 0.8 * step};
    const double radii[4] = {root_radius, tip_radius, tip_radius, root_radius};
    for (int i = 0; i < 4; ++i)
      outline.emplace_back(radii[i] * std::cos(angles[i]), radii[i] * std::sin(angles[i]));
  }
  // the outline is star-shaped about the axis: fans from the cap centres close it
  TriangleMesh m;
  const int n = static_cast<int>(outline.size());
  const double h = 0.5 * thickness;
  for (const auto& p : outline) m.vertices.push_back(Vec3(p.x(), p.y(), -h));
  for (const auto& p : outline) m.vertices.push_back(Vec3(p.x(), p.y(), h));
  const int bottom = 2 * n, top = 2 * n + 1;
  m.vertices.push_back(Vec3(0, 0, -h));
  m.vertices.push_back(Vec3(0, 0, h));
  for (int i = 0; i < n; ++i) {
    const int i1 = (i + 1) % n;
    m.triangles.emplace_back(i, i1, n + i1);
    m.triangles.emplace_back(i, n + i1, n + i);
    m.triangles.emplace_back(bottom, i1, i);
    m.triangles.emplace_back(top, n + i, n + i1);
  }
  return m;
}

const std::vector<std::string>& ProceduralShapeNames() {
  static const std::vector<std::string> kNames = {"capsule", "cone", "gear", "torus", "torus_knot"};
  return kNames;
}

bool IsProceduralShape(const std::string& name) {
  for (const auto& n : ProceduralShapeNames()) {
    if (n == name) return true;
  }
  return false;
}

TriangleMesh MakeProceduralMesh(const std::string& name) {
  TriangleMesh m;
  if (name == "cone")
    m = MakeCone(0.5, 1.0, 48);
  else if (name == "capsule")
    m = MakeCapsule(0.25, 0.5, 32, 8);
  else if (name == "torus")
    m = MakeTorus(0.35, 0.15, 48, 16);
  else if (name == "gear")
    m = MakeGear(12, 0.4, 0.5, 0.3);
  else if (name == "torus_knot")
    m = MakeTorusKnot(2, 3, 0.4, 0.1, 192, 12);
  else {
    std::string valid;
    for (const auto& n : ProceduralShapeNames()) valid += (valid.empty() ? "" : ", ") + n;
    throw InputError("unknown procedural shape '" + name + "' (valid: " + valid + ")");
  }
  return NormalizeMesh(m, "procedural shape '" + name + "'");
}

}  // namespace ft::scenes
