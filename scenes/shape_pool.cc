#include "scenes/shape_pool.h"

#include "core/error.h"
#include "scenes/mesh_loader.h"
#include "scenes/object_geometry.h"
#include "scenes/procedural_meshes.h"

namespace ft::scenes {

void CheckShapeName(const std::string& name, const std::string& where) {
  if (IsProceduralShape(name)) return;
  for (Shape s : AllShapes()) {
    if (name == ShapeName(s)) return;
  }
  std::string valid;
  for (Shape s : AllShapes()) valid += std::string(valid.empty() ? "" : ", ") + ShapeName(s);
  for (const auto& p : ProceduralShapeNames()) valid += ", " + p;
  throw InputError(where + ": unknown shape '" + name + "' (valid: " + valid +
                   "; mesh files go in mesh_dir / --mesh-dir)");
}

std::vector<ShapeOption> BuildShapePool(const PresetConfig& config) {
  std::vector<ShapeOption> pool;
  for (const auto& name : config.shapes) {
    CheckShapeName(name, "preset '" + config.name + "': shapes");
    ShapeOption o;
    o.name = name;
    if (IsProceduralShape(name)) {
      o.shape = Shape::kMesh;
      o.mesh = MakeMeshShape(name, "procedural", MakeProceduralMesh(name),
                             "procedural shape '" + name + "'");
    } else {
      o.shape = ShapeFromName(name);
    }
    pool.push_back(std::move(o));
  }
  if (!config.mesh_dir.empty()) {
    for (const LoadedMesh& m : LoadMeshDirectory(config.mesh_dir)) {
      ShapeOption o;
      o.name = m.name;
      o.shape = Shape::kMesh;
      o.mesh = MakeMeshShape(m.name, m.file.string(), m.mesh, "mesh '" + m.file.string() + "'",
                             m.file_sha256);
      pool.push_back(std::move(o));
    }
  }
  if (pool.empty())
    throw InputError("preset '" + config.name +
                     "': no shapes to draw from (shapes is empty and no mesh_dir / --mesh-dir)");
  return pool;
}

std::shared_ptr<const MeshShape> ResolveMeshShape(const std::string& name,
                                                  const std::string& source,
                                                  const std::string& sha256,
                                                  const std::string& where) {
  if (source == "procedural") {
    auto shape = MakeMeshShape(name, source, MakeProceduralMesh(name), where);
    if (shape->sha256 != sha256) {
      throw InputError(where + ": procedural shape '" + name +
                       "' no longer matches its sha256 "
                       "(made by another futuretracks version?)");
    }
    return shape;
  }
  const LoadedMesh m = LoadMeshFile(source);
  if (m.file_sha256 != sha256) {
    throw InputError(where + ": mesh file '" + source +
                     "' changed since the scene was made (sha256 differs)");
  }
  return MakeMeshShape(name, source, m.mesh, where, m.file_sha256);
}

}  // namespace ft::scenes
