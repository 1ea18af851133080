#pragma once
// Exact ray casts, in double precision, against the surfaces of a scene at one frame: the
// simulated shapes themselves for spheres (radius scale / 2) and cylinders (radius and half
// height scale / 2 along local +z, caps included, scenes/shape.h), the triangle meshes the
// renderer draws for cubes and mesh shapes (render/mesh.h; cast through each mesh's bounding
// volume hierarchy, render/mesh_bvh.h, which finds the same nearest triangle as testing every
// one), each posed and scaled as the renderer poses it, and the floor plane z = 0. The
// renderer draws spheres and cylinders as the same analytic shapes (ray-cast impostors), so a
// cast and the label pass agree on every pixel centre up to float rounding of the GPU's own
// intersection.
#include <Eigen/Core>
#include <limits>
#include <vector>

#include "render/camera.h"
#include "render/mesh.h"
#include "render/pose.h"
#include "scenes/scene_spec.h"

namespace ft::render {

// Instance ids, as in the rendered id buffer: 0 = floor (and background), i = scene.objects[i-1].
inline constexpr int kFloorId = 0;
// No surface hit (the ray leaves the scene).
inline constexpr int kNoHit = -1;

struct RayHit {
  int object = kNoHit;  // kNoHit, kFloorId, or the 1-based object id
  double distance = std::numeric_limits<double>::infinity();  // along the unit ray, m
  Eigen::Vector3d world_point = Eigen::Vector3d::Zero();
  // In the hit object's local frame (m, scale applied: world = R * local + p); for the floor
  // the world point itself.
  Eigen::Vector3d local_point = Eigen::Vector3d::Zero();
  // Unit surface normal in the same frame as local_point: analytic and outward for spheres
  // and cylinders, the hit triangle's (facing the ray's side is not guaranteed) for cubes and
  // meshes; the floor's is +z.
  Eigen::Vector3d local_normal = Eigen::Vector3d::Zero();
};

// Möller–Trumbore ray/triangle intersection, two-sided. Returns the ray parameter t > t_min
// of the hit, or a negative number on a miss.
double IntersectTriangle(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                         const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c, double t_min = 0.0);

// The first entry t > 0 of the ray origin + t * direction (unit direction) into the sphere of
// `radius` centred on the origin, or a negative number on a miss (or from inside).
double IntersectSphere(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                       double radius);
// The same for the solid cylinder of `radius` and half height `half_height` along +z, centred
// on the origin, caps included; sets *normal to the outward unit normal at the entry point.
double IntersectCylinder(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                         double radius, double half_height, Eigen::Vector3d* normal);

// The scene's surfaces at one frame, ready to cast many rays. Holds references to `meshes`,
// which must outlive it. Read-only after construction (thread-safe Cast()).
class SceneRayCaster {
 public:
  // `poses[i]` places scene.objects[i]. Throws ft::InputError if the counts differ.
  SceneRayCaster(const scenes::SceneSpec& scene, const MeshLibrary& meshes,
                 const std::vector<Pose>& poses);

  // The nearest surface along `ray` (objects and the floor plane), or object == kNoHit.
  RayHit Cast(const Ray& ray) const;
  // The first surface of object `id` (1-based) alone along `ray`, or object == kNoHit.
  RayHit CastObject(const Ray& ray, int id) const;

  int objects() const { return static_cast<int>(objects_.size()); }

 private:
  struct Object {
    scenes::Shape shape = scenes::Shape::kCube;
    const MeshBvh* bvh = nullptr;  // cubes and meshes: their triangles
    Eigen::Vector3d position;
    Eigen::Matrix3d local_from_world;  // R^T
    double scale = 1.0;
    double bounding_radius = 0.0;  // m, world
  };
  // Object `i`'s first surface along `ray` nearer than `limit`: fills *hit (object id i + 1)
  // and returns true, or returns false.
  bool Intersect(std::size_t i, const Ray& ray, double limit, RayHit* hit) const;

  std::vector<Object> objects_;
};

}  // namespace ft::render
