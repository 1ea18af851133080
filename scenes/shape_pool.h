#pragma once
// The shapes a preset draws from, resolved once per dataset: primitive names, procedural
// mesh shapes and the mesh files of the preset's mesh_dir.
#include <memory>
#include <string>
#include <vector>

#include "scenes/preset.h"
#include "scenes/scene_spec.h"

namespace ft::scenes {

struct ShapeOption {
  std::string name;  // "cube", "torus", "teapot", ...
  Shape shape = Shape::kCube;
  std::shared_ptr<const MeshShape> mesh;  // set for Shape::kMesh
};

// Throws ft::InputError naming `where` unless `name` is a primitive or procedural shape.
void CheckShapeName(const std::string& name, const std::string& where);

// The pool for `config`: its `shapes` in order, then the files of `mesh_dir` (sorted).
// Throws ft::InputError for unknown names and bad mesh files (naming the file).
std::vector<ShapeOption> BuildShapePool(const PresetConfig& config);

// The mesh shape an object of scene.json names: a procedural shape rebuilt from its name,
// or a mesh file re-read from `source` whose bytes must still hash to `sha256`.
std::shared_ptr<const MeshShape> ResolveMeshShape(const std::string& name,
                                                  const std::string& source,
                                                  const std::string& sha256,
                                                  const std::string& where);

}  // namespace ft::scenes
