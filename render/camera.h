#pragma once
// The pinhole camera of a scene (Kubric's: 35 mm focal length on a 32 mm wide sensor, so
// fx = fy = 280 px and cx = cy = 128 at 256x256), and the OpenGL matrices that rasterise
// exactly what Project() computes.
//
// Conventions (docs/format.md, scenes/scene_spec.h):
// - camera frame: x right, y down, z forward (OpenCV); depth means camera z, in metres;
// - image: x right, y down, the centre of pixel (i, j) is at (i + 0.5, j + 0.5).
// The GL matrices keep image y pointing down in window coordinates, so row 0 of a
// glReadPixels() buffer is the top image row (no flip) and a fragment at window coordinates
// (i + 0.5, j + 0.5) is the pixel centre Project() calls (i + 0.5, j + 0.5).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "scenes/scene_spec.h"

namespace ft::render {

// The largest supported image side (px).
inline constexpr int kMaxResolution = 2048;

// A ray in world coordinates: points origin + t * direction, t >= 0; direction unit length.
struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};

// A world point seen by the camera: image position (px) and depth (camera z, m). The pixel is
// meaningful only when depth > 0 (in front of the camera's centre).
struct Projection {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  double depth = 0.0;
};

class Camera {
 public:
  // Throws ft::InputError if the image size is outside 1..kMaxResolution, the focal length or
  // sensor width is not positive, or the clip range is not 0 < near < far.
  explicit Camera(const scenes::CameraSpec& spec);

  int width() const { return width_; }
  int height() const { return height_; }
  double near_clip() const { return near_; }
  double far_clip() const { return far_; }
  // Intrinsics K (px).
  const Eigen::Matrix3d& intrinsics() const { return k_; }
  double fx() const { return k_(0, 0); }
  double fy() const { return k_(1, 1); }
  double cx() const { return k_(0, 2); }
  double cy() const { return k_(1, 2); }
  // Camera centre in the world (m) and rotation camera-to-world (columns: x, y, z axes).
  const Eigen::Vector3d& position() const { return position_; }
  const Eigen::Matrix3d& world_from_camera() const { return world_from_camera_; }

  // World point -> camera frame (m).
  Eigen::Vector3d WorldToCamera(const Eigen::Vector3d& world) const {
    return world_from_camera_.transpose() * (world - position_);
  }
  // World point -> pixel and depth. For depth <= 0 the pixel is left at zero.
  Projection Project(const Eigen::Vector3d& world) const;
  // The world point at image position `pixel` (px) with camera depth `depth` (m).
  Eigen::Vector3d Unproject(const Eigen::Vector2d& pixel, double depth) const;
  // The ray from the camera centre through image position `pixel` (px), in the world.
  Ray RayThrough(const Eigen::Vector2d& pixel) const;

  // OpenGL matrices, column-major as glUniformMatrix4fv(..., GL_FALSE, m.data()) expects.
  // view: world -> camera frame (x right, y down, z forward).
  // projection: camera frame -> clip, with x_ndc = 2u / W - 1 and y_ndc = 2v / H - 1 for the
  // projected pixel (u, v) (so window y = image y), w_clip = camera z, and depth mapping
  // [near, far] -> [-1, 1]. Front faces (counter-clockwise seen from outside) therefore wind
  // clockwise in window coordinates: use glFrontFace(GL_CW).
  Eigen::Matrix4d ViewMatrix() const;
  Eigen::Matrix4d ProjectionMatrix() const;

 private:
  int width_ = 0;
  int height_ = 0;
  double near_ = 0.1;
  double far_ = 1000.0;
  Eigen::Matrix3d k_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d world_from_camera_ = Eigen::Matrix3d::Identity();
};

// A perspective projection for an image of width x height px with intrinsics K and clip
// range [near, far], in the convention of Camera::ProjectionMatrix(). Shared with the shadow
// map's light camera.
Eigen::Matrix4d PerspectiveFromIntrinsics(const Eigen::Matrix3d& k, int width, int height,
                                          double near_clip, double far_clip);

}  // namespace ft::render
