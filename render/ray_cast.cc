#include "render/ray_cast.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace ft::render {

double IntersectTriangle(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                         const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c, double t_min) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d p = direction.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return -1.0;  // ray parallel to the triangle's plane
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = origin - a;
  const double u = s.dot(p) * inv;
  if (u < 0.0 || u > 1.0) return -1.0;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = direction.dot(q) * inv;
  if (v < 0.0 || u + v > 1.0) return -1.0;
  const double t = e2.dot(q) * inv;
  return t > t_min ? t : -1.0;
}

SceneRayCaster::SceneRayCaster(const scenes::SceneSpec& scene, const MeshLibrary& meshes,
                               const std::vector<Pose>& poses) {
  if (poses.size() != scene.objects.size()) {
    throw InputError("render::SceneRayCaster::SceneRayCaster(): " + std::to_string(poses.size()) +
                     " poses for " + std::to_string(scene.objects.size()) + " objects");
  }
  objects_.reserve(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    Object o;
    o.mesh = &meshes.Get(scene.objects[i]);
    o.position = poses[i].position;
    o.scale = scene.objects[i].scale;
    o.local_from_world = poses[i].rotation.toRotationMatrix().transpose() / o.scale;
    o.bounding_radius = o.mesh->BoundingRadius() * o.scale * (1.0 + 1e-9);
    objects_.push_back(o);
  }
}

RayHit SceneRayCaster::Cast(const Ray& ray) const {
  RayHit best;
  // floor plane z = 0, seen from either side
  if (ray.direction.z() != 0.0) {
    const double t = -ray.origin.z() / ray.direction.z();
    if (t > 0.0) {
      best.object = kFloorId;
      best.distance = t;
      best.world_point = ray.origin + t * ray.direction;
      best.world_point.z() = 0.0;
      best.local_point = best.world_point;
      best.local_normal = Eigen::Vector3d::UnitZ();
    }
  }
  // objects: bounding-sphere rejection, then every triangle in the unit mesh frame
  // (the ray parameter t is the same in both frames)
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const Object& o = objects_[i];
    const Eigen::Vector3d oc = o.position - ray.origin;
    const double along = oc.dot(ray.direction);
    const double r2 = o.bounding_radius * o.bounding_radius;
    const double perp2 = oc.squaredNorm() - along * along;
    if (perp2 > r2) continue;
    if (along + o.bounding_radius < 0.0) continue;
    if (along - std::sqrt(r2 - perp2) > best.distance) continue;
    const Eigen::Vector3d lo = o.local_from_world * (ray.origin - o.position);
    const Eigen::Vector3d ld = o.local_from_world * ray.direction;
    const Mesh& mesh = *o.mesh;
    double nearest = best.distance;
    int hit_triangle = -1;
    for (int tri = 0; tri < mesh.triangle_count(); ++tri) {
      const Eigen::Vector3d a = mesh.positions[mesh.indices[3 * tri]].cast<double>();
      const Eigen::Vector3d b = mesh.positions[mesh.indices[3 * tri + 1]].cast<double>();
      const Eigen::Vector3d c = mesh.positions[mesh.indices[3 * tri + 2]].cast<double>();
      const double t = IntersectTriangle(lo, ld, a, b, c);
      if (t > 0.0 && t < nearest) {
        nearest = t;
        hit_triangle = tri;
      }
    }
    if (hit_triangle >= 0) {
      best.object = static_cast<int>(i) + 1;
      best.distance = nearest;
      best.world_point = ray.origin + nearest * ray.direction;
      best.local_point = o.scale * (lo + nearest * ld);
      const Eigen::Vector3d a = mesh.positions[mesh.indices[3 * hit_triangle]].cast<double>();
      const Eigen::Vector3d b = mesh.positions[mesh.indices[3 * hit_triangle + 1]].cast<double>();
      const Eigen::Vector3d c = mesh.positions[mesh.indices[3 * hit_triangle + 2]].cast<double>();
      best.local_normal = (b - a).cross(c - a).normalized();
    }
  }
  return best;
}

}  // namespace ft::render
