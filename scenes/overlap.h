#pragma once
// Exact intersection test between two posed convex primitives (GJK on support functions).
// Used by scene placement to reject objects that touch one another.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "scenes/scene_spec.h"
#include "scenes/shape.h"

namespace ft::scenes {

// A primitive placed in the world: centre of mass `position` (m), `rotation` world from local.
struct PosedShape {
  Shape shape = Shape::kCube;
  const MeshShape* mesh = nullptr;  // kMesh: the object's mesh shape (its hull is used)
  double scale = 1.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

// World-frame support point of `s` in world direction `dir`.
Eigen::Vector3d WorldSupport(const PosedShape& s, const Eigen::Vector3d& dir);

// True if the two solids intersect or touch (their Minkowski difference contains the origin).
bool ShapesOverlap(const PosedShape& a, const PosedShape& b);

}  // namespace ft::scenes
