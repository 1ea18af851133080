#pragma once
// Exact ray casts, in double precision, against the same triangle meshes the renderer draws
// (render/mesh.h), posed and scaled as the renderer poses them, plus the floor plane z = 0.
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
  // Unit normal of the hit triangle (facing the ray's side is not guaranteed), in the same
  // frame as local_point; the floor's is +z.
  Eigen::Vector3d local_normal = Eigen::Vector3d::Zero();
};

// Möller–Trumbore ray/triangle intersection, two-sided. Returns the ray parameter t > t_min
// of the hit, or a negative number on a miss.
double IntersectTriangle(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                         const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c, double t_min = 0.0);

// The scene's surfaces at one frame, ready to cast many rays. Holds references to `meshes`,
// which must outlive it. Read-only after construction (thread-safe Cast()).
class SceneRayCaster {
 public:
  // `poses[i]` places scene.objects[i]. Throws ft::InputError if the counts differ.
  SceneRayCaster(const scenes::SceneSpec& scene, const MeshLibrary& meshes,
                 const std::vector<Pose>& poses);

  // The nearest surface along `ray` (objects and the floor plane), or object == kNoHit.
  RayHit Cast(const Ray& ray) const;

 private:
  struct Object {
    const Mesh* mesh = nullptr;
    Eigen::Vector3d position;
    Eigen::Matrix3d local_from_world;  // R^T / scale (to the unit mesh frame)
    double scale = 1.0;
    double bounding_radius = 0.0;  // m, world
  };
  std::vector<Object> objects_;
};

}  // namespace ft::render
