#pragma once
// Rigid poses of the scene's objects at one frame, as the renderer and the ray caster consume
// them: world = rotation * local + position, local coordinates in metres (the unit shape
// scaled by the object's scale).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "scenes/scene_spec.h"
#include "scenes/trajectory.h"

namespace ft::render {

struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();            // centre of mass, m
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // world from local, unit
};

// The poses of every object at frame t of `trajectory` (quaternions renormalised, so a pose
// stored in float32 and read back still gives a rigid transform). Requires 0 <= t < frames.
std::vector<Pose> PosesAt(const scenes::Trajectory& trajectory, int t);

// The scene's initial placement (what frame 0 of every rollout holds), as a one-frame
// trajectory: lets a caller render or track the scene without running physics.
scenes::Trajectory PlacementTrajectory(const scenes::SceneSpec& scene);

}  // namespace ft::render
