#include "render/tracks.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "render/ray_cast.h"
#include "render_test_util.h"

namespace ft::render {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(QueryGrid, DefaultPointsAreCellCentres) {
  const TrackOptions options;
  EXPECT_EQ(QueryPosition(options, 256, 256, 0, 0), Eigen::Vector2d(4, 4));
  EXPECT_EQ(QueryPosition(options, 256, 256, 1, 0), Eigen::Vector2d(12, 4));
  EXPECT_EQ(QueryPosition(options, 256, 256, 31, 31), Eigen::Vector2d(252, 252));
  TrackOptions coarse;
  coarse.grid_x = 16;
  coarse.grid_y = 8;
  EXPECT_EQ(QueryPosition(coarse, 256, 128, 2, 3), Eigen::Vector2d(40, 56));
}

struct BadCase {
  std::string name;
  int grid_x, grid_y, width, height, frames;
  std::string message;
};

class TrackValidationTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(TrackValidationTest, IsAClearInputError) {
  const BadCase& c = GetParam();
  TrackOptions options;
  options.grid_x = c.grid_x;
  options.grid_y = c.grid_y;
  EXPECT_THAT([&] { ValidateTracks(options, c.width, c.height, c.frames); },
              ThrowsMessage<InputError>(HasSubstr(c.message)));
}

INSTANTIATE_TEST_SUITE_P(
    Bad, TrackValidationTest,
    ::testing::Values(BadCase{"GridDoesNotDivide", 30, 30, 256, 256, 24,
                              "grid 30x30 does not divide the resolution 256x256"},
                      BadCase{"GridDoesNotDivideHeight", 32, 24, 256, 256, 24, "does not divide"},
                      BadCase{"ZeroGrid", 0, 32, 256, 256, 24, "must be positive"},
                      BadCase{"OneFrame", 32, 32, 256, 256, 1, "T >= 2 frames, got 1"},
                      BadCase{"NoFrames", 32, 32, 256, 256, 0, "T >= 2"},
                      BadCase{"ResolutionTooLarge", 32, 32, 4096, 4096, 24, "outside 1..2048"},
                      BadCase{"ResolutionZero", 32, 32, 0, 256, 24, "outside 1..2048"}),
    [](const auto& info) { return info.param.name; });

TEST(TrackValidation, AcceptsGoodConfigs) {
  TrackOptions options;
  EXPECT_NO_THROW(ValidateTracks(options, 256, 256, 24));
  EXPECT_NO_THROW(ValidateTracks(options, 2048, 2048, 2));
  options.grid_x = 64;
  options.grid_y = 16;
  EXPECT_NO_THROW(ValidateTracks(options, 512, 256, 2));
}

class TracksGeometryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = testing::MoviScene(11);
    scene_.camera.width = scene_.camera.height = 64;
    options_.grid_x = options_.grid_y = 16;
    trajectory_ = testing::SyntheticTrajectory(scene_, 4);
    camera_ = std::make_unique<Camera>(scene_.camera);
    points_ = CastQueryPoints(*camera_, scene_, meshes_, PosesAt(trajectory_, 0), options_);
    tracks_ = ComputeTracks(*camera_, scene_, meshes_, points_, trajectory_, options_);
  }

  scenes::SceneSpec scene_;
  TrackOptions options_;
  MeshLibrary meshes_;
  scenes::Trajectory trajectory_;
  std::unique_ptr<Camera> camera_;
  QueryPoints points_;
  Tracks tracks_;
};

TEST_F(TracksGeometryTest, ShapesAndQueryObjects) {
  EXPECT_EQ(tracks_.frames, 4);
  EXPECT_EQ(tracks_.xy.size(), 4u * 16 * 16 * 2);
  EXPECT_EQ(tracks_.visible.size(), 4u * 16 * 16);
  ASSERT_EQ(tracks_.query_objects.size(), 16u * 16);
  int on_objects = 0;
  for (int q = 0; q < 256; ++q) {
    EXPECT_EQ(tracks_.query_objects[q], std::max(points_.object[q], 0));
    on_objects += points_.object[q] > 0;
  }
  EXPECT_GT(on_objects, 0);
}

TEST_F(TracksGeometryTest, FrameZeroEqualsTheGridExactly) {
  for (int gy = 0; gy < 16; ++gy) {
    for (int gx = 0; gx < 16; ++gx) {
      const int q = gy * 16 + gx;
      const Eigen::Vector2d g = QueryPosition(options_, 64, 64, gx, gy);
      EXPECT_EQ(tracks_.xy[2 * q], static_cast<float>(g.x()));
      EXPECT_EQ(tracks_.xy[2 * q + 1], static_cast<float>(g.y()));
    }
  }
}

TEST_F(TracksGeometryTest, FloorPointsAreConstantAndObjectPointsMove) {
  int moved = 0;
  for (int q = 0; q < 256; ++q) {
    for (int t = 1; t < 4; ++t) {
      const float dx = tracks_.xy[(t * 256 + q) * 2] - tracks_.xy[2 * q];
      const float dy = tracks_.xy[(t * 256 + q) * 2 + 1] - tracks_.xy[2 * q + 1];
      if (points_.object[q] == kFloorId) {
        EXPECT_EQ(dx, 0.0f);
        EXPECT_EQ(dy, 0.0f);
      } else if (points_.object[q] > 0 && std::hypot(dx, dy) > 0.5f) {
        ++moved;
      }
    }
  }
  EXPECT_GT(moved, 0);
}

// A visible point is the first surface along the camera ray through its projection.
TEST_F(TracksGeometryTest, VisiblePointsAreTheFirstSurfaceHit) {
  int visible = 0, confirmed = 0;
  for (int t = 0; t < 4; ++t) {
    const SceneRayCaster caster(scene_, meshes_, PosesAt(trajectory_, t));
    for (int q = 0; q < 256; ++q) {
      if (!tracks_.visible[t * 256 + q]) continue;
      ++visible;
      const Eigen::Vector2d p(tracks_.xy[(t * 256 + q) * 2], tracks_.xy[(t * 256 + q) * 2 + 1]);
      const RayHit hit = caster.Cast(camera_->RayThrough(p));
      if (hit.object == points_.object[q]) ++confirmed;
    }
  }
  EXPECT_GT(visible, 256);
  EXPECT_GE(confirmed, 0.99 * visible);
}

// Query points on spheres and cylinders lie on the simulated shapes (1e-9 m), with the
// analytic normal: the fixture's scene with every object made a sphere, then a cylinder.
TEST_F(TracksGeometryTest, CurvedQueryPointsLieOnTheSimulatedShapes) {
  for (scenes::Shape shape : {scenes::Shape::kSphere, scenes::Shape::kCylinder}) {
    scenes::SceneSpec scene = scene_;
    for (auto& o : scene.objects) o.shape = shape;
    const QueryPoints points =
        CastQueryPoints(*camera_, scene, meshes_, PosesAt(trajectory_, 0), options_);
    int on_objects = 0;
    for (int q = 0; q < 256; ++q) {
      if (points.object[q] <= 0) continue;
      ++on_objects;
      const Eigen::Vector3d& p = points.local[q];
      const Eigen::Vector3d& n = points.normal[q];
      const double r = 0.5 * scene.objects[points.object[q] - 1].scale;
      if (shape == scenes::Shape::kSphere) {
        ASSERT_NEAR(p.norm(), r, 1e-9);
        ASSERT_LT((n - p / r).norm(), 1e-9);
      } else {
        const double radial = p.head<2>().norm(), axial = std::abs(p.z());
        ASSERT_LE(radial, r + 1e-9);
        ASSERT_LE(axial, r + 1e-9);
        if (std::abs(n.z()) == 1.0) {
          ASSERT_NEAR(axial, r, 1e-9);
        } else {
          ASSERT_NEAR(radial, r, 1e-9);
          ASSERT_LT((n - Eigen::Vector3d(p.x(), p.y(), 0) / r).norm(), 1e-9);
        }
      }
    }
    EXPECT_GT(on_objects, 10) << scenes::ShapeName(shape);
  }
}

TEST_F(TracksGeometryTest, FrameZeroVisibilityMatchesTheQueryHit) {
  int visible = 0, hits = 0;
  for (int q = 0; q < 256; ++q) {
    if (points_.object[q] == kNoHit) continue;
    ++hits;
    visible += tracks_.visible[q];
  }
  // the pixel containing a query point shows the same surface almost always (not at edges)
  EXPECT_GE(visible, 0.95 * hits);
}

// Visibility follows the scene's geometry at each frame, with nothing rendered: object 1 moved
// in front of the camera at frame 1 hides every other point whose pixel it covers (the first
// surface along the pixel-centre ray), and the points it covers in neither frame keep their
// frame-0 visibility (nothing else moves).
TEST_F(TracksGeometryTest, AnOccluderHidesExactlyThePixelsItCovers) {
  const int n_objects = trajectory_.objects();
  scenes::Trajectory two(2, n_objects);
  for (int i = 0; i < n_objects; ++i) {
    for (int t = 0; t < 2; ++t) {
      two.SetPose(t, i, trajectory_.Position(0, i), trajectory_.Rotation(0, i));
    }
  }
  const Eigen::Vector3d forward = camera_->world_from_camera().col(2);
  two.SetPose(1, 0, camera_->position() + 4.0 * forward, trajectory_.Rotation(0, 0));
  const Tracks tracks = ComputeTracks(*camera_, scene_, meshes_, points_, two, options_);
  const SceneRayCaster before(scene_, meshes_, PosesAt(two, 0));
  const SceneRayCaster moved(scene_, meshes_, PosesAt(two, 1));
  int hidden = 0, kept = 0;
  for (int q = 0; q < 256; ++q) {
    if (points_.object[q] == 1) continue;
    // the points of the other objects and the floor do not move: the same pixel in both frames
    ASSERT_EQ(tracks.xy[2 * (256 + q)], tracks.xy[2 * q]);
    ASSERT_EQ(tracks.xy[2 * (256 + q) + 1], tracks.xy[2 * q + 1]);
    const Eigen::Vector2d centre(std::floor(tracks.xy[2 * q]) + 0.5,
                                 std::floor(tracks.xy[2 * q + 1]) + 0.5);
    if (moved.Cast(camera_->RayThrough(centre)).object == 1) {
      EXPECT_EQ(tracks.visible[256 + q], 0) << "query " << q;
      hidden += tracks.visible[q];
    } else if (before.Cast(camera_->RayThrough(centre)).object != 1) {
      EXPECT_EQ(tracks.visible[256 + q], tracks.visible[q]) << "query " << q;
      kept += tracks.visible[q];
    }
  }
  EXPECT_GT(hidden, 10);  // visible at frame 0, covered at frame 1
  EXPECT_GT(kept, 10);
}

TEST_F(TracksGeometryTest, RejectsInconsistentInputs) {
  scenes::SceneSpec fewer = scene_;
  fewer.objects.pop_back();
  EXPECT_THAT([&] { ComputeTracks(*camera_, fewer, meshes_, points_, trajectory_, options_); },
              ThrowsMessage<InputError>(HasSubstr("for a scene of")));
  TrackOptions other = options_;
  other.grid_x = 8;
  EXPECT_THAT([&] { ComputeTracks(*camera_, scene_, meshes_, points_, trajectory_, other); },
              ThrowsMessage<InputError>(HasSubstr("different grid")));
  const scenes::Trajectory one(1, trajectory_.objects());
  EXPECT_THAT([&] { ComputeTracks(*camera_, scene_, meshes_, points_, one, options_); },
              ThrowsMessage<InputError>(HasSubstr("T >= 2")));
}

}  // namespace
}  // namespace ft::render
