#pragma once
// Convex hulls (Qhull) of meshes: the collision shape of every non-primitive object in both
// physics engines. Rendering and tracks keep the mesh itself.
#include "scenes/triangle_mesh.h"

namespace ft::scenes {

// The convex hull of `mesh`'s vertices as a closed triangle mesh, wound outward, with only
// the hull's vertices kept. Deterministic for the same input. Throws ft::InputError naming
// `where` if the points are degenerate (flat or collinear) or Qhull fails.
TriangleMesh ConvexHull(const TriangleMesh& mesh, const std::string& where);

}  // namespace ft::scenes
