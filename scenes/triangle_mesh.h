#pragma once
// Closed triangle meshes for non-primitive shapes (the movi-a-ood preset and user meshes):
// validation, exact mass properties (divergence theorem over signed tetrahedra) and the
// normalisation every mesh shape gets: principal axes as the local frame, the centre of mass
// at the origin, and a bounding box whose largest side is 1 (the unit size of every shape,
// docs/format.md).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace ft::scenes {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;   // m
  std::vector<Eigen::Vector3i> triangles;  // vertex indices, counter-clockwise seen from outside
};

// Volume, centre of mass and inertia of the solid a closed mesh bounds, at unit density.
struct MassProperties {
  double volume = 0.0;                                 // m^3
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();   // kg m^2 per (kg/m^3), about centroid
};

// Limits applied to meshes from files.
inline constexpr std::size_t kMaxMeshVertices = 2'000'000;
inline constexpr std::size_t kMaxMeshTriangles = 4'000'000;

// Throws ft::InputError naming `where` unless the mesh is non-empty, within the limits above,
// has finite vertices and in-range indices, and bounds a positive volume (outward winding).
void ValidateMesh(const TriangleMesh& mesh, const std::string& where);

MassProperties ComputeMassProperties(const TriangleMesh& mesh);

// Moves the mesh to its principal frame (rotation only when the inertia is not already
// diagonal), centres it on its centre of mass and scales it so the largest side of its
// axis-aligned bounding box is 1. Validates first (ft::InputError naming `where`).
TriangleMesh NormalizeMesh(const TriangleMesh& mesh, const std::string& where);

// Half extents of the bounding box of the mesh scaled by `scale` and rotated by `rotation`.
Eigen::Vector3d MeshAabbHalfExtents(const TriangleMesh& mesh, double scale,
                                    const Eigen::Matrix3d& rotation);

// The vertex farthest along `dir` (local frame, scaled).
Eigen::Vector3d MeshSupport(const TriangleMesh& mesh, double scale, const Eigen::Vector3d& dir);

// SHA-256 of the mesh's vertex and index bytes (identifies a mesh in scene.json).
std::string MeshHash(const TriangleMesh& mesh);

}  // namespace ft::scenes
