#pragma once
// Every object's pose at every frame of one rollout of a scene: frame 0 is the scene's initial
// placement, frame k the state at t = k / fps (docs/format.md, poses). Physics engines
// (sim/engine.h) write it; the renderer and the track computation (render/) read it.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

namespace ft::scenes {

// World-frame poses, [frames][objects][7] = (x, y, z, qw, qx, qy, qz), in double precision;
// the position is the object's centre of mass, the quaternion rotates local to world.
class Trajectory {
 public:
  static constexpr int kPoseSize = 7;

  Trajectory() = default;
  Trajectory(int frames, int objects)
      : frames_(frames),
        objects_(objects),
        data_(static_cast<std::size_t>(frames) * objects * kPoseSize, 0.0) {}

  int frames() const { return frames_; }
  int objects() const { return objects_; }

  void SetPose(int t, int i, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
    double* d = At(t, i);
    d[0] = p.x();
    d[1] = p.y();
    d[2] = p.z();
    d[3] = q.w();
    d[4] = q.x();
    d[5] = q.y();
    d[6] = q.z();
  }
  Eigen::Vector3d Position(int t, int i) const {
    const double* d = At(t, i);
    return {d[0], d[1], d[2]};
  }
  Eigen::Quaterniond Rotation(int t, int i) const {
    const double* d = At(t, i);
    return Eigen::Quaterniond(d[3], d[4], d[5], d[6]);
  }
  const std::vector<double>& data() const { return data_; }

 private:
  double* At(int t, int i) {
    return &data_[(static_cast<std::size_t>(t) * objects_ + i) * kPoseSize];
  }
  const double* At(int t, int i) const {
    return &data_[(static_cast<std::size_t>(t) * objects_ + i) * kPoseSize];
  }

  int frames_ = 0;
  int objects_ = 0;
  std::vector<double> data_;
};

}  // namespace ft::scenes
