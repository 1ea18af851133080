#include "render/ray_cast.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "render/mesh_bvh.h"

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

double IntersectSphere(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                       double radius) {
  // from the point of closest approach (no cancellation between |origin|^2 and r^2)
  const double along = origin.dot(direction);
  const Eigen::Vector3d closest = origin - along * direction;
  const double h2 = radius * radius - closest.squaredNorm();
  if (h2 < 0.0) return -1.0;
  const double t = -along - std::sqrt(h2);
  return t > 0.0 ? t : -1.0;
}

double IntersectCylinder(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                         double radius, double half_height, Eigen::Vector3d* normal) {
  // the ray's interval inside the slab |z| <= half_height, then inside the infinite cylinder;
  // the entry is the later of the two entries
  double enter = -std::numeric_limits<double>::infinity();
  double leave = std::numeric_limits<double>::infinity();
  bool cap = false;
  if (direction.z() != 0.0) {
    const double a = (-half_height - origin.z()) / direction.z();
    const double b = (half_height - origin.z()) / direction.z();
    enter = std::min(a, b);
    leave = std::max(a, b);
    cap = true;
  } else if (std::abs(origin.z()) > half_height) {
    return -1.0;
  }
  const double a = direction.head<2>().squaredNorm();
  if (a > 0.0) {
    // closest approach to the axis in the xy plane, as for the sphere
    const double along = origin.head<2>().dot(direction.head<2>()) / a;
    const Eigen::Vector2d closest = origin.head<2>() - along * direction.head<2>();
    const double h2 = (radius * radius - closest.squaredNorm()) / a;
    if (h2 < 0.0) return -1.0;
    const double h = std::sqrt(h2);
    if (-along - h > enter) {
      enter = -along - h;
      cap = false;
    }
    leave = std::min(leave, -along + h);
  } else if (origin.head<2>().squaredNorm() > radius * radius) {
    return -1.0;
  }
  if (!(enter <= leave) || !(enter > 0.0)) return -1.0;
  if (normal != nullptr) {
    if (cap) {
      *normal = Eigen::Vector3d(0, 0, direction.z() > 0.0 ? -1.0 : 1.0);
    } else {
      const Eigen::Vector3d p = origin + enter * direction;
      *normal = Eigen::Vector3d(p.x(), p.y(), 0.0).normalized();
    }
  }
  return enter;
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
    o.shape = scene.objects[i].shape;
    o.position = poses[i].position;
    o.scale = scene.objects[i].scale;
    o.local_from_world = poses[i].rotation.toRotationMatrix().transpose();
    double radius = 0.5;  // sphere
    if (o.shape == scenes::Shape::kCylinder) {
      radius = std::sqrt(0.5);
    } else if (o.shape != scenes::Shape::kSphere) {
      o.bvh = &meshes.Bvh(scene.objects[i]);
      radius = o.bvh->bounding_radius();
    }
    o.bounding_radius = radius * o.scale * (1.0 + 1e-9);
    objects_.push_back(o);
  }
}

bool SceneRayCaster::Intersect(std::size_t i, const Ray& ray, double limit, RayHit* hit) const {
  const Object& o = objects_[i];
  // bounding-sphere rejection
  const Eigen::Vector3d oc = o.position - ray.origin;
  const double along = oc.dot(ray.direction);
  const double r2 = o.bounding_radius * o.bounding_radius;
  const double perp2 = oc.squaredNorm() - along * along;
  if (perp2 > r2) return false;
  if (along + o.bounding_radius < 0.0) return false;
  if (along - std::sqrt(r2 - perp2) > limit) return false;
  // the object's local frame (m): the ray parameter is the world distance
  const Eigen::Vector3d lo = o.local_from_world * (ray.origin - o.position);
  const Eigen::Vector3d ld = o.local_from_world * ray.direction;
  const double half = 0.5 * o.scale;
  double t = -1.0;
  Eigen::Vector3d normal;
  if (o.shape == scenes::Shape::kSphere) {
    t = IntersectSphere(lo, ld, half);
  } else if (o.shape == scenes::Shape::kCylinder) {
    t = IntersectCylinder(lo, ld, half, half, &normal);
  } else {
    // the nearest triangle of the unit mesh (lo / scale + t ld / scale: the same t)
    const TriangleHit tri = o.bvh->Nearest(lo / o.scale, ld / o.scale, limit);
    if (tri.triangle < 0) return false;
    t = tri.t;
    const Eigen::Vector3d& a = o.bvh->Corner(tri.triangle, 0);
    normal =
        (o.bvh->Corner(tri.triangle, 1) - a).cross(o.bvh->Corner(tri.triangle, 2) - a).normalized();
  }
  if (!(t > 0.0) || !(t < limit)) return false;
  hit->object = static_cast<int>(i) + 1;
  hit->distance = t;
  hit->world_point = ray.origin + t * ray.direction;
  hit->local_point = lo + t * ld;
  if (o.shape == scenes::Shape::kSphere) {
    // on the sphere to rounding: the normal is the radius direction
    hit->local_normal = hit->local_point.normalized();
    hit->local_point = half * hit->local_normal;
  } else {
    hit->local_normal = normal;
  }
  return true;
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
  for (std::size_t i = 0; i < objects_.size(); ++i) Intersect(i, ray, best.distance, &best);
  return best;
}

RayHit SceneRayCaster::CastObject(const Ray& ray, int id) const {
  FT_CHECK_MSG(id >= 1 && id <= objects(), "SceneRayCaster::CastObject(): no object " << id);
  RayHit hit;
  Intersect(static_cast<std::size_t>(id - 1), ray, std::numeric_limits<double>::infinity(), &hit);
  return hit;
}

}  // namespace ft::render
