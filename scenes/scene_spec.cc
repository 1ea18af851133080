#include "scenes/scene_spec.h"

#include "core/error.h"

namespace ft::scenes {

Eigen::Matrix3d CameraSpec::Intrinsics() const {
  const double f = focal_length_mm / sensor_width_mm * width;
  Eigen::Matrix3d k;
  k << f, 0, 0.5 * width, 0, f, 0.5 * height, 0, 0, 1;
  return k;
}

Eigen::Matrix3d CameraSpec::WorldFromCameraRotation() const {
  const Eigen::Vector3d forward = (look_at - position).normalized();
  const Eigen::Vector3d right = forward.cross(up);
  FT_CHECK_MSG(right.norm() > 1e-9, "camera looks along its up vector");
  const Eigen::Vector3d x = right.normalized();
  const Eigen::Vector3d y = forward.cross(x);  // image down
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = forward;
  return r;
}

}  // namespace ft::scenes
