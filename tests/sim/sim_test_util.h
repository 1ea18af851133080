#pragma once
// Inputs shared by the engine tests: sampled movi-a scenes with their first future's initial
// velocities.
#include <cstdint>
#include <string>
#include <vector>

#include "core/rng.h"
#include "scenes/preset.h"
#include "scenes/scene_sampler.h"
#include "scenes/scene_spec.h"

namespace ft::sim::testing {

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
