#include "render/camera.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace ft::render {

Camera::Camera(const scenes::CameraSpec& spec) {
  const std::string fn = "render::Camera::Camera(): ";
  if (spec.width < 1 || spec.height < 1 || spec.width > kMaxResolution ||
      spec.height > kMaxResolution) {
    throw InputError(fn + "resolution " + std::to_string(spec.width) + "x" +
                     std::to_string(spec.height) + " is outside 1.." +
                     std::to_string(kMaxResolution) + " px");
  }
  if (!(spec.focal_length_mm > 0) || !(spec.sensor_width_mm > 0)) {
    throw InputError(fn + "focal length and sensor width must be positive");
  }
  if (!(spec.near_clip > 0) || !(spec.far_clip > spec.near_clip)) {
    throw InputError(fn + "clip range must satisfy 0 < near < far, got near " +
                     std::to_string(spec.near_clip) + " far " + std::to_string(spec.far_clip));
  }
  if ((spec.look_at - spec.position).norm() < 1e-9) {
    throw InputError(fn + "camera position equals its look-at point");
  }
  width_ = spec.width;
  height_ = spec.height;
  near_ = spec.near_clip;
  far_ = spec.far_clip;
  k_ = spec.Intrinsics();
  position_ = spec.position;
  world_from_camera_ = spec.WorldFromCameraRotation();
}

Projection Camera::Project(const Eigen::Vector3d& world) const {
  const Eigen::Vector3d c = WorldToCamera(world);
  Projection p;
  p.depth = c.z();
  if (c.z() > 0) {
    p.pixel = Eigen::Vector2d(fx() * c.x() / c.z() + cx(), fy() * c.y() / c.z() + cy());
  }
  return p;
}

Eigen::Vector3d Camera::Unproject(const Eigen::Vector2d& pixel, double depth) const {
  const Eigen::Vector3d c((pixel.x() - cx()) / fx() * depth, (pixel.y() - cy()) / fy() * depth,
                          depth);
  return world_from_camera_ * c + position_;
}

Ray Camera::RayThrough(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector3d c((pixel.x() - cx()) / fx(), (pixel.y() - cy()) / fy(), 1.0);
  Ray ray;
  ray.origin = position_;
  ray.direction = (world_from_camera_ * c).normalized();
  return ray;
}

Eigen::Matrix4d Camera::ViewMatrix() const {
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.topLeftCorner<3, 3>() = world_from_camera_.transpose();
  v.topRightCorner<3, 1>() = -world_from_camera_.transpose() * position_;
  return v;
}

Eigen::Matrix4d Camera::ProjectionMatrix() const {
  return PerspectiveFromIntrinsics(k_, width_, height_, near_, far_);
}

Eigen::Matrix4d PerspectiveFromIntrinsics(const Eigen::Matrix3d& k, int width, int height,
                                          double near_clip, double far_clip) {
  // u = fx x / z + cx  =>  x_ndc = 2u / W - 1 = (2 fx / W) x / z + (2 cx / W - 1); same for y
  // (no sign flip: window y grows with image y). w_clip = z; z_ndc(near) = -1, z_ndc(far) = 1.
  const double n = near_clip, f = far_clip;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2.0 * k(0, 0) / width;
  p(0, 1) = 2.0 * k(0, 1) / width;
  p(0, 2) = 2.0 * k(0, 2) / width - 1.0;
  p(1, 1) = 2.0 * k(1, 1) / height;
  p(1, 2) = 2.0 * k(1, 2) / height - 1.0;
  p(2, 2) = (f + n) / (f - n);
  p(2, 3) = -2.0 * f * n / (f - n);
  p(3, 2) = 1.0;
  return p;
}

}  // namespace ft::render
