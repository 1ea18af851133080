#pragma once
// Closed meshes of the out-of-distribution shapes, generated in code (before normalisation;
// scenes::NormalizeMesh brings each to the unit bounding box centred on its centre of mass).
#include <string>
#include <vector>

#include "scenes/triangle_mesh.h"

namespace ft::scenes {

// Names of the procedural shapes: "capsule", "cone", "gear", "torus", "torus_knot".
const std::vector<std::string>& ProceduralShapeNames();
// True if `name` is one of them.
bool IsProceduralShape(const std::string& name);
// The mesh of a procedural shape (normalised); ft::InputError for an unknown name.
TriangleMesh MakeProceduralMesh(const std::string& name);

// The generators (un-normalised, axis along local z where there is one).
TriangleMesh MakeCone(double radius, double height, int segments);
TriangleMesh MakeTorus(double major_radius, double minor_radius, int major_segments,
                       int minor_segments);
TriangleMesh MakeCapsule(double radius, double cylinder_length, int segments, int rings);
TriangleMesh MakeGear(int teeth, double root_radius, double tip_radius, double thickness);
TriangleMesh MakeTorusKnot(int p, int q, double radius, double tube_radius, int segments,
                           int tube_segments);

}  // namespace ft::scenes
