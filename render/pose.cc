#include "render/pose.h"

#include "core/error.h"

namespace ft::render {

std::vector<Pose> PosesAt(const scenes::Trajectory& trajectory, int t) {
  FT_CHECK_MSG(t >= 0 && t < trajectory.frames(),
               "frame " << t << " of a " << trajectory.frames() << "-frame trajectory");
  std::vector<Pose> poses(trajectory.objects());
  for (int i = 0; i < trajectory.objects(); ++i) {
    poses[i].position = trajectory.Position(t, i);
    poses[i].rotation = trajectory.Rotation(t, i).normalized();
  }
  return poses;
}

scenes::Trajectory PlacementTrajectory(const scenes::SceneSpec& scene) {
  const int n = static_cast<int>(scene.objects.size());
  scenes::Trajectory trajectory(1, n);
  for (int i = 0; i < n; ++i) {
    trajectory.SetPose(0, i, scene.objects[i].position, scene.objects[i].rotation);
  }
  return trajectory;
}

}  // namespace ft::render
