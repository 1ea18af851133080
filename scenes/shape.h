#pragma once
// Primitive shapes and their exact geometry. Every shape is defined at unit size centred on
// its centre of mass in its local frame (metres): cube edge 1, cylinder diameter 1 and height
// 1 with its axis along local +z, sphere diameter 1. An object's `scale` multiplies all
// lengths uniformly.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace ft::scenes {

// Primitive shapes have exact analytic geometry; kMesh objects carry a normalised triangle
// mesh (ObjectSpec::mesh, scenes/triangle_mesh.h) and collide as its convex hull.
enum class Shape { kCube, kCylinder, kSphere, kMesh };

// "cube", "cylinder", "sphere", "mesh".
const char* ShapeName(Shape shape);
// Inverse of ShapeName; throws ft::InputError listing the valid names.
Shape ShapeFromName(const std::string& name);
// The primitive shapes (every shape but kMesh), in enum order.
const std::vector<Shape>& AllShapes();

// The functions below are for the primitive shapes (kMesh: see scenes/object_geometry.h).
// Volume of the unit-size shape (m^3): cube 1, cylinder pi/4, sphere pi/6.
double UnitVolume(Shape shape);

// Principal moments of inertia (kg m^2) about the centre of mass, in the local frame, of the
// shape at `scale` with total `mass` (uniform density).
Eigen::Vector3d PrincipalInertia(Shape shape, double scale, double mass);

// Half extents of the axis-aligned box bounding the shape at `scale` rotated by `rotation`
// (world from local).
Eigen::Vector3d RotatedAabbHalfExtents(Shape shape, double scale,
                                       const Eigen::Quaterniond& rotation);

// Support point of the shape at `scale` in local direction `dir` (the point of the shape
// farthest along `dir`), local frame.
Eigen::Vector3d LocalSupport(Shape shape, double scale, const Eigen::Vector3d& dir);

}  // namespace ft::scenes
