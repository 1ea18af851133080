#include "scenes/object_geometry.h"

#include "core/error.h"
#include "scenes/convex_hull.h"

namespace ft::scenes {

double ObjectVolume(const ObjectSpec& o) {
  const double s3 = o.scale * o.scale * o.scale;
  if (o.shape != Shape::kMesh) return UnitVolume(o.shape) * s3;
  FT_CHECK(o.mesh != nullptr);
  return o.mesh->unit.volume * s3;
}

Eigen::Vector3d ObjectPrincipalInertia(const ObjectSpec& o) {
  if (o.shape != Shape::kMesh) return PrincipalInertia(o.shape, o.scale, o.mass);
  FT_CHECK(o.mesh != nullptr);
  // unit-density inertia scales with length^5; per unit mass that is I_unit s^2 / V_unit
  return o.mesh->unit.inertia.diagonal() * (o.scale * o.scale * o.mass / o.mesh->unit.volume);
}

Eigen::Vector3d ObjectAabbHalfExtents(const ObjectSpec& o, const Eigen::Quaterniond& rotation) {
  if (o.shape != Shape::kMesh) return RotatedAabbHalfExtents(o.shape, o.scale, rotation);
  FT_CHECK(o.mesh != nullptr);
  return MeshAabbHalfExtents(o.mesh->hull, o.scale, rotation.normalized().toRotationMatrix());
}

std::shared_ptr<const MeshShape> MakeMeshShape(const std::string& name, const std::string& source,
                                               const TriangleMesh& mesh, const std::string& where,
                                               const std::string& file_sha256) {
  auto shape = std::make_shared<MeshShape>();
  shape->name = name;
  shape->source = source;
  shape->mesh = NormalizeMesh(mesh, where);
  shape->sha256 = file_sha256.empty() ? MeshHash(shape->mesh) : file_sha256;
  shape->hull = ConvexHull(shape->mesh, where);
  shape->unit = ComputeMassProperties(shape->mesh);
  return shape;
}

}  // namespace ft::scenes
