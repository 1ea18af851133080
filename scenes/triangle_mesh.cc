#include "scenes/triangle_mesh.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <utility>

#include "core/checksum.h"
#include "core/error.h"

namespace ft::scenes {

void ValidateMesh(const TriangleMesh& mesh, const std::string& where) {
  auto fail = [&](const std::string& what) { throw InputError(where + ": " + what); };
  if (mesh.vertices.empty() || mesh.triangles.empty()) fail("the mesh is empty (no triangles)");
  if (mesh.vertices.size() > kMaxMeshVertices) {
    fail(std::to_string(mesh.vertices.size()) + " vertices exceed the limit of " +
         std::to_string(kMaxMeshVertices));
  }
  if (mesh.triangles.size() > kMaxMeshTriangles) {
    fail(std::to_string(mesh.triangles.size()) + " triangles exceed the limit of " +
         std::to_string(kMaxMeshTriangles));
  }
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite())
      fail("vertex " + std::to_string(i) + " is not finite (NaN or Inf)");
  }
  const int n = static_cast<int>(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    if ((tri.array() < 0).any() || (tri.array() >= n).any()) {
      fail("triangle " + std::to_string(t) + " refers to a vertex out of range");
    }
  }
  // closed and consistently oriented: every directed edge (a, b) has exactly one twin (b, a)
  std::vector<std::pair<long long, long long>> edges;
  edges.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) edges.emplace_back(t[k], t[(k + 1) % 3]);
  }
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) {
    fail("the mesh is not a manifold (an edge is used twice in the same direction)");
  }
  std::size_t open_edges = 0;
  for (const auto& [a, b] : edges) {
    if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(b, a))) ++open_edges;
  }
  if (open_edges > 0) {
    fail("the mesh is not closed (" + std::to_string(open_edges) +
         " edges border a hole); a solid needs a watertight surface");
  }
  const MassProperties m = ComputeMassProperties(mesh);
  Eigen::Vector3d lo = mesh.vertices[0], hi = mesh.vertices[0];
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double box = (hi - lo).prod();
  if (!(box > 0) || !(m.volume > 1e-6 * box)) {
    fail("the mesh does not bound a solid (volume " + std::to_string(m.volume) +
         "; expected a closed surface wound counter-clockwise seen from outside)");
  }
}

MassProperties ComputeMassProperties(const TriangleMesh& mesh) {
  // each triangle and the origin span a signed tetrahedron; for one with vertices
  // 0, a, b, c: V = a.(b x c) / 6, first moment V (a + b + c) / 4 and second moment
  // integral of x x^T = V / 20 (a a^T + b b^T + c c^T + s s^T), s = a + b + c
  double volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  // a reference point inside the bounding box keeps the sums well conditioned
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices) ref += v;
  if (!mesh.vertices.empty()) ref /= static_cast<double>(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]] - ref, b = mesh.vertices[t[1]] - ref,
                          c = mesh.vertices[t[2]] - ref;
    const double v = a.dot(b.cross(c)) / 6.0;
    const Eigen::Vector3d s = a + b + c;
    volume += v;
    first += v * s / 4.0;
    second +=
        v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  MassProperties m;
  m.volume = volume;
  if (!(std::abs(volume) > 0)) return m;
  const Eigen::Vector3d c = first / volume;
  m.centroid = ref + c;
  // second moment about the centroid, then inertia = tr(C) I - C
  const Eigen::Matrix3d cov = second - volume * c * c.transpose();
  m.inertia = cov.trace() * Eigen::Matrix3d::Identity() - cov;
  return m;
}

TriangleMesh NormalizeMesh(const TriangleMesh& input, const std::string& where) {
  ValidateMesh(input, where);
  const MassProperties m = ComputeMassProperties(input);
  TriangleMesh mesh = input;

  // principal frame: rotate only if the inertia has noticeable off-diagonal terms, so shapes
  // built symmetric about their axes keep them
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // local from input
  const Eigen::Matrix3d off = m.inertia - Eigen::Matrix3d(m.inertia.diagonal().asDiagonal());
  if (off.norm() > 1e-9 * m.inertia.norm()) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m.inertia);
    Eigen::Matrix3d axes = eig.eigenvectors();  // columns, ascending moments
    for (int k = 0; k < 3; ++k) {
      // deterministic sign: the largest component of each axis is positive
      Eigen::Index i;
      axes.col(k).cwiseAbs().maxCoeff(&i);
      if (axes(i, k) < 0) axes.col(k) = -axes.col(k);
    }
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
    rotation = axes.transpose();
  }
  for (auto& v : mesh.vertices) v = rotation * (v - m.centroid);

  // unit bounding box: the largest side becomes 1
  Eigen::Vector3d lo = mesh.vertices[0], hi = mesh.vertices[0];
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double scale = 1.0 / (hi - lo).maxCoeff();
  for (auto& v : mesh.vertices) v *= scale;
  return mesh;
}

Eigen::Vector3d MeshAabbHalfExtents(const TriangleMesh& mesh, double scale,
                                    const Eigen::Matrix3d& rotation) {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices) out = out.cwiseMax((rotation * v).cwiseAbs());
  return scale * out;
}

Eigen::Vector3d MeshSupport(const TriangleMesh& mesh, double scale, const Eigen::Vector3d& dir) {
  const Eigen::Vector3d* best = &mesh.vertices.front();
  double best_dot = best->dot(dir);
  for (const auto& v : mesh.vertices) {
    const double d = v.dot(dir);
    if (d > best_dot) {
      best_dot = d;
      best = &v;
    }
  }
  return scale * *best;
}

std::string MeshHash(const TriangleMesh& mesh) {
  std::string bytes;
  bytes.append(reinterpret_cast<const char*>(mesh.vertices.data()),
               mesh.vertices.size() * sizeof(Eigen::Vector3d));
  bytes.append(reinterpret_cast<const char*>(mesh.triangles.data()),
               mesh.triangles.size() * sizeof(Eigen::Vector3i));
  return Sha256Hex(bytes);
}

}  // namespace ft::scenes
