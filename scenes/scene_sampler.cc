#include "scenes/scene_sampler.h"

#include <cmath>

#include "core/error.h"
#include "core/rng.h"
#include "scenes/object_geometry.h"
#include "scenes/overlap.h"

namespace ft::scenes {
namespace {

Eigen::Vector3d UniformVec(Rng& rng, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = rng.Uniform(lo[i], hi[i]);
  return v;
}

template <typename T>
const T& Choose(Rng& rng, const std::vector<T>& options) {
  return options[static_cast<std::size_t>(
      rng.UniformInt(0, static_cast<std::int64_t>(options.size()) - 1))];
}

PosedShape Posed(const ObjectSpec& o) {
  return {o.shape, o.mesh.get(), o.scale, o.position, o.rotation};
}

// One attempt at a whole scene; false if some object could not be placed.
bool TrySampleScene(const PresetConfig& c, const std::vector<ShapeOption>& pool, Rng& rng,
                    SceneSpec* scene) {
  // camera and lights
  scene->camera = c.camera;
  scene->camera.position +=
      UniformVec(rng, Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(c.camera_jitter));
  scene->lights = c.lights;
  for (auto& light : scene->lights) {
    light.position +=
        UniformVec(rng, Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(c.light_jitter));
  }

  // objects
  const int count = static_cast<int>(rng.UniformInt(c.min_objects, c.max_objects));
  scene->objects.clear();
  for (int k = 0; k < count; ++k) {
    ObjectSpec o;
    const ShapeOption& shape = Choose(rng, pool);
    o.shape = shape.shape;
    o.mesh = shape.mesh;
    const SizeOption& size = Choose(rng, c.sizes);
    o.size_label = size.name;
    o.scale = size.scale;
    const ColorOption& color = Choose(rng, c.colors);
    o.color_name = color.name;
    o.color_rgb = color.rgb255 / 255.0;
    o.material = Choose(rng, c.materials);
    o.mass = ObjectVolume(o) * o.material.density;
    const double u1 = rng.Uniform(), u2 = rng.Uniform(), u3 = rng.Uniform();
    o.rotation = UniformRotation(u1, u2, u3);

    const Eigen::Vector3d half = ObjectAabbHalfExtents(o, o.rotation);
    const Eigen::Vector3d lo = c.spawn_min + half, hi = c.spawn_max - half;
    if (!(lo.array() <= hi.array()).all()) return false;  // object larger than the box
    bool placed = false;
    for (int t = 0; t < c.max_placement_tries && !placed; ++t) {
      o.position = UniformVec(rng, lo, hi);
      placed = o.position.z() - half.z() > 0.0;  // never touching the floor
      for (const auto& other : scene->objects) {
        if (!placed) break;
        placed = !ShapesOverlap(Posed(o), Posed(other));
      }
    }
    if (!placed) return false;
    scene->objects.push_back(o);
  }
  return true;
}

}  // namespace

Eigen::Quaterniond UniformRotation(double u1, double u2, double u3) {
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double t2 = 2.0 * M_PI * u2, t3 = 2.0 * M_PI * u3;
  Eigen::Quaterniond q(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3));
  q.normalize();
  // canonical sign: w >= 0
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

SceneSpec SampleScene(const PresetConfig& config, std::uint64_t scene_seed) {
  return SampleScene(config, BuildShapePool(config), scene_seed);
}

SceneSpec SampleScene(const PresetConfig& config, const std::vector<ShapeOption>& pool,
                      std::uint64_t scene_seed) {
  SceneSpec scene;
  scene.preset = config.name;
  scene.seed = scene_seed;
  scene.gravity = config.gravity;
  scene.floor = config.floor;
  scene.velocity = config.velocity;
  scene.timing = config.timing;
  for (int attempt = 0; attempt < config.max_scene_attempts; ++attempt) {
    Rng rng(DeriveSeed(scene_seed, static_cast<std::uint64_t>(attempt)));
    if (TrySampleScene(config, pool, rng, &scene)) {
      scene.placement_attempt = attempt;
      return scene;
    }
  }
  throw InputError("scenes::SampleScene(): preset '" + config.name +
                   "': could not place the objects in " +
                   std::to_string(config.max_scene_attempts) +
                   " attempts (spawn box too small for the object count and sizes?)");
}

InitialVelocities SampleVelocities(const SceneSpec& scene, std::uint64_t future_seed) {
  Rng rng(future_seed);
  InitialVelocities v;
  v.reserve(scene.objects.size());
  for (const auto& o : scene.objects) {
    Eigen::Vector3d vel = UniformVec(rng, scene.velocity.min, scene.velocity.max);
    if (scene.velocity.toward_origin) vel -= Eigen::Vector3d(o.position.x(), o.position.y(), 0.0);
    v.push_back(vel);
  }
  return v;
}

}  // namespace ft::scenes
