#pragma once
// Draws scenes and futures from a preset. Pure functions of (config, seed): the same inputs
// give the same scene on any thread, in any order.
#include <cstdint>
#include <vector>

#include "scenes/preset.h"
#include "scenes/scene_spec.h"
#include "scenes/shape_pool.h"

namespace ft::scenes {

// Samples the initial state of the scene with counter-based seed `scene_seed`.
//
// Draw order (part of the format: changing it changes every dataset): camera jitter, light
// jitters, object count, then per object shape, size, colour, material, rotation (uniform,
// Shoemake), and placement tries. A placement try draws a position uniformly in the spawn box
// shrunk by the rotated object's AABB and is rejected if the object touches the floor or any
// placed object. After max_placement_tries failures for one object the whole scene is drawn
// again from DeriveSeed(scene_seed, attempt + 1); SceneSpec::placement_attempt records how
// many times. Throws ft::InputError if max_scene_attempts are exhausted (an impossible config).
SceneSpec SampleScene(const PresetConfig& config, std::uint64_t scene_seed);
// The same with the shape pool built once by the caller (scenes::BuildShapePool(config)).
SceneSpec SampleScene(const PresetConfig& config, const std::vector<ShapeOption>& pool,
                      std::uint64_t scene_seed);

// Draws the initial linear velocities of one future from the scene's velocity law, with the
// future's counter-based seed (see ft::FutureSeed). Angular velocities are zero.
InitialVelocities SampleVelocities(const SceneSpec& scene, std::uint64_t future_seed);

// A rotation drawn uniformly from SO(3) with three uniforms (Shoemake 1992).
Eigen::Quaterniond UniformRotation(double u1, double u2, double u3);

}  // namespace ft::scenes
