#pragma once
// Geometry of an object whatever its shape: primitives analytically (scenes/shape.h), mesh
// shapes from their normalised mesh (mass properties) and its convex hull (bounds, support).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "scenes/scene_spec.h"

namespace ft::scenes {

// Volume of the object at its scale (m^3).
double ObjectVolume(const ObjectSpec& o);
// Principal moments of inertia about the centre of mass, local frame, for o.mass (kg m^2).
Eigen::Vector3d ObjectPrincipalInertia(const ObjectSpec& o);
// Half extents of the object's bounding box when rotated by `rotation` (world from local).
Eigen::Vector3d ObjectAabbHalfExtents(const ObjectSpec& o, const Eigen::Quaterniond& rotation);

// Builds a mesh shape: normalises `mesh`, computes its hull and unit mass properties.
// Throws ft::InputError naming `where` for a mesh that is not a valid solid.
std::shared_ptr<const MeshShape> MakeMeshShape(const std::string& name, const std::string& source,
                                               const TriangleMesh& mesh, const std::string& where,
                                               const std::string& file_sha256 = "");

}  // namespace ft::scenes
