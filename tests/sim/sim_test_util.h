#pragma once
// Inputs shared by the engine tests: hand-built scenes of primitives, and sampled movi-a scenes
// with their first future's initial velocities.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "scenes/preset.h"
#include "scenes/scene_sampler.h"
#include "scenes/scene_spec.h"
#include "scenes/shape.h"

namespace ft::sim::testing {

inline const scenes::MaterialSpec& Material(const std::string& name) {
  static const scenes::PresetConfig kPreset = scenes::PresetByName("movi-a");
  for (const auto& m : kPreset.materials) {
    if (m.name == name) return m;
  }
  throw InputError("no material " + name);
}

inline scenes::ObjectSpec MakeObject(
    scenes::Shape shape, double scale, const std::string& material, const Eigen::Vector3d& position,
    const Eigen::Quaterniond& rotation = Eigen::Quaterniond::Identity()) {
  scenes::ObjectSpec o;
  o.shape = shape;
  o.scale = scale;
  o.material = Material(material);
  o.mass = scenes::UnitVolume(shape) * o.material.density * scale * scale * scale;
  o.position = position;
  o.rotation = rotation;
  return o;
}

// A scene of `objects` on the default movi-a floor under gravity (0, 0, -10), sampled at `fps`
// with `substeps` steps per frame for `seconds` (frames cover t = 0 .. seconds).
inline scenes::SceneSpec MakeScene(std::vector<scenes::ObjectSpec> objects, double seconds,
                                   double fps = 60.0, int substeps = 4) {
  scenes::SceneSpec s;
  s.objects = std::move(objects);
  s.timing.fps = fps;
  s.timing.substeps = substeps;
  s.timing.frames = static_cast<int>(std::lround(seconds * fps)) + 1;
  return s;
}

inline scenes::InitialVelocities AtRest(const scenes::SceneSpec& s) {
  return scenes::InitialVelocities(s.objects.size(), Eigen::Vector3d::Zero());
}

struct SampledScenes {
  std::vector<scenes::SceneSpec> scenes;
  std::vector<scenes::InitialVelocities> velocities;  // future 0 of each scene
};

// `count` movi-a scenes of at least `min_objects` objects, scene k drawn from
// SceneSeed(dataset_seed, split, k).
inline SampledScenes SampleMoviA(int min_objects, std::uint64_t dataset_seed,
                                 const std::string& split, int count) {
  scenes::PresetConfig config = scenes::PresetByName("movi-a");
  config.min_objects = min_objects;
  SampledScenes out;
  for (int k = 0; k < count; ++k) {
    out.scenes.push_back(scenes::SampleScene(config, SceneSeed(dataset_seed, split, k)));
    out.velocities.push_back(
        scenes::SampleVelocities(out.scenes.back(), FutureSeed(out.scenes.back().seed, 0)));
  }
  return out;
}

}  // namespace ft::sim::testing
