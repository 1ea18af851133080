#include "render/camera.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"

namespace ft::render {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(Camera, KubricIntrinsicsAt256) {
  const Camera camera{scenes::CameraSpec{}};
  EXPECT_DOUBLE_EQ(camera.fx(), 280.0);
  EXPECT_DOUBLE_EQ(camera.fy(), 280.0);
  EXPECT_DOUBLE_EQ(camera.cx(), 128.0);
  EXPECT_DOUBLE_EQ(camera.cy(), 128.0);
  EXPECT_EQ(camera.width(), 256);
  EXPECT_EQ(camera.height(), 256);
}

TEST(Camera, IntrinsicsScaleWithResolution) {
  scenes::CameraSpec spec;
  spec.width = spec.height = 512;
  const Camera camera(spec);
  EXPECT_DOUBLE_EQ(camera.fx(), 560.0);
  EXPECT_DOUBLE_EQ(camera.cx(), 256.0);
}

TEST(Camera, LookAtPointProjectsToTheImageCentre) {
  const Camera camera{scenes::CameraSpec{}};
  const Projection p = camera.Project(Eigen::Vector3d::Zero());
  EXPECT_NEAR(p.pixel.x(), 128.0, 1e-12);
  EXPECT_NEAR(p.pixel.y(), 128.0, 1e-12);
  EXPECT_NEAR(p.depth, scenes::CameraSpec{}.position.norm(), 1e-12);
}

TEST(Camera, ImageAxesPointRightAndDown) {
  // world up projects upwards in the image (smaller y); the camera's right is +x
  const Camera camera{scenes::CameraSpec{}};
  const Projection up = camera.Project(Eigen::Vector3d(0, 0, 1));
  EXPECT_LT(up.pixel.y(), 128.0);
  const Eigen::Vector3d right = camera.world_from_camera().col(0);
  EXPECT_GT(camera.Project(right).pixel.x(), 128.0);
  EXPECT_NEAR(right.z(), 0.0, 1e-12);  // no roll: right is horizontal
}

// A point built independently from K and the camera pose at a known pixel and depth
// re-projects onto that pixel to far better than 0.01 px.
TEST(Camera, ReprojectionErrorOfAKnownPointIsBelowAHundredthOfAPixel) {
  scenes::CameraSpec spec;
  spec.position = Eigen::Vector3d(7.9, -6.1, 5.8);
  const Camera camera(spec);
  const Eigen::Matrix3d k = spec.Intrinsics();
  const Eigen::Matrix3d r = spec.WorldFromCameraRotation();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> px(0.0, 256.0), depth(2.0, 40.0);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector2d pixel(px(rng), px(rng));
    const double z = depth(rng);
    const Eigen::Vector3d camera_point = z * k.inverse() * Eigen::Vector3d(pixel.x(), pixel.y(), 1);
    const Eigen::Vector3d world = r * camera_point + spec.position;
    const Projection p = camera.Project(world);
    EXPECT_LT((p.pixel - pixel).norm(), 0.01);
    EXPECT_LT((p.pixel - pixel).norm(), 1e-9);
    EXPECT_NEAR(p.depth, z, 1e-9);
    EXPECT_LT((camera.Unproject(pixel, z) - world).norm(), 1e-9);
  }
}

TEST(Camera, RayThroughAPixelPassesThroughItsUnprojections) {
  const Camera camera{scenes::CameraSpec{}};
  const Eigen::Vector2d pixel(12.5, 200.25);
  const Ray ray = camera.RayThrough(pixel);
  EXPECT_NEAR(ray.direction.norm(), 1.0, 1e-12);
  for (double d : {1.0, 5.0, 30.0}) {
    const Eigen::Vector3d p = camera.Unproject(pixel, d);
    const Eigen::Vector3d on_ray = p - ray.origin;
    EXPECT_LT((on_ray.normalized() - ray.direction).norm(), 1e-12);
  }
}

// The GL matrices put a projected point at the window position of its pixel and its depth
// into [-1, 1] over [near, far]: what is rasterised at pixel centre (i + 0.5, j + 0.5) is
// what Project() maps there.
TEST(Camera, GlMatricesMatchProject) {
  const Camera camera{scenes::CameraSpec{}};
  const Eigen::Matrix4d pv = camera.ProjectionMatrix() * camera.ViewMatrix();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d world(u(rng), u(rng), u(rng) + 5.0);
    const Projection p = camera.Project(world);
    const Eigen::Vector4d clip = pv * world.homogeneous();
    EXPECT_NEAR(clip.w(), p.depth, 1e-9);
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    EXPECT_NEAR((ndc.x() + 1) / 2 * camera.width(), p.pixel.x(), 1e-9);
    EXPECT_NEAR((ndc.y() + 1) / 2 * camera.height(), p.pixel.y(), 1e-9);
  }
  auto ndc_z = [&](double depth) {
    const Eigen::Vector4d clip = pv * camera.Unproject({30, 40}, depth).homogeneous();
    return clip.z() / clip.w();
  };
  EXPECT_NEAR(ndc_z(camera.near_clip()), -1.0, 1e-9);
  EXPECT_NEAR(ndc_z(camera.far_clip()), 1.0, 1e-9);
}

TEST(Camera, RejectsBadSpecs) {
  scenes::CameraSpec spec;
  spec.width = 4096;
  EXPECT_THAT([&] { Camera{spec}; },
              ThrowsMessage<InputError>(HasSubstr("resolution 4096x256 is outside 1..2048")));
  spec = {};
  spec.height = 0;
  EXPECT_THROW(Camera{spec}, InputError);
  spec = {};
  spec.near_clip = 0.0;
  EXPECT_THAT([&] { Camera{spec}; }, ThrowsMessage<InputError>(HasSubstr("0 < near < far")));
  spec = {};
  spec.focal_length_mm = -1;
  EXPECT_THROW(Camera{spec}, InputError);
  spec = {};
  spec.look_at = spec.position;
  EXPECT_THROW(Camera{spec}, InputError);
}

}  // namespace
}  // namespace ft::render
