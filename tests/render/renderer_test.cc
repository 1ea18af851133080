#include "render/renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>

#include "core/error.h"
#include "render/ray_cast.h"
#include "render_test_util.h"

namespace ft::render {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// One context, meshes and renderer for the whole test binary (main thread).
class RendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    context_ = OsmesaContext::Create().release();
    meshes_ = new MeshLibrary();
    renderer_ = new Renderer(*context_, *meshes_);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete meshes_;
    delete context_;
  }

  static OsmesaContext* context_;
  static MeshLibrary* meshes_;
  static Renderer* renderer_;
};
OsmesaContext* RendererTest::context_ = nullptr;
MeshLibrary* RendererTest::meshes_ = nullptr;
Renderer* RendererTest::renderer_ = nullptr;

// A scene with one object of `shape` resting on the floor in front of the camera.
scenes::SceneSpec SingleObject(scenes::Shape shape, bool metallic,
                               const Eigen::Vector3d& color = {0.68, 0.14, 0.14}) {
  scenes::SceneSpec scene = testing::MoviScene(1);
  scene.objects.resize(1);
  auto& o = scene.objects[0];
  o.shape = shape;
  o.scale = 1.4;
  o.position = {0, 0, 0.7};
  o.rotation = Eigen::Quaterniond::Identity();
  o.color_rgb = color;
  o.material.metallic = metallic;
  return scene;
}

TEST_F(RendererTest, LabelsAgreeWithRayCastsAtPixelCentres) {
  for (std::uint64_t seed : {3u, 8u}) {
    const auto scene = testing::MoviScene(seed);
    renderer_->BeginScene(scene);
    const auto poses = PosesAt(testing::SyntheticTrajectory(scene, 6), 5);
    std::vector<std::uint8_t> ids;
    std::vector<float> depth;
    renderer_->RenderLabels(poses, &ids, &depth);
    const Camera& camera = renderer_->camera();
    ASSERT_EQ(ids.size(), 256u * 256u);
    const SceneRayCaster caster(scene, *meshes_, poses);
    int agree = 0, total = 0, depth_ok = 0;
    std::set<int> seen;
    for (int y = 0; y < 256; y += 2) {
      for (int x = 0; x < 256; x += 2) {
        const RayHit hit = caster.Cast(camera.RayThrough({x + 0.5, y + 0.5}));
        const int id = ids[y * 256 + x];
        seen.insert(id);
        ++total;
        if (hit.object == id) {
          ++agree;
          const double z = camera.WorldToCamera(hit.world_point).z();
          if (std::abs(depth[y * 256 + x] - z) <= 1e-3 * z) ++depth_ok;
        }
      }
    }
    EXPECT_GE(agree, 0.998 * total) << "seed " << seed;
    EXPECT_GE(depth_ok, 0.998 * agree) << "seed " << seed;
    EXPECT_GT(seen.size(), 2u);
  }
}

TEST_F(RendererTest, RgbIsDeterministicAndLooksLikeTheScene) {
  const auto scene = testing::MoviScene(4);
  renderer_->BeginScene(scene);
  const auto poses = PosesAt(PlacementTrajectory(scene), 0);
  std::vector<std::uint8_t> a, b;
  renderer_->RenderRgb(poses, &a);
  renderer_->RenderRgb(poses, &b);
  ASSERT_EQ(a.size(), 256u * 256u * 3u);
  EXPECT_EQ(a, b);
  // the bottom rows are floor: grey (r = g = b within the warm/cool light tint) and mid-bright
  for (int x = 0; x < 256; x += 16) {
    const std::uint8_t* p = &a[(250 * 256 + x) * 3];
    EXPECT_NEAR(p[0], p[2], 25);
    EXPECT_GT(p[1], 80);
    EXPECT_LT(p[1], 220);
  }
}

// Shadows: the floor right below a cube (seen past it) is darker than open floor.
TEST_F(RendererTest, ObjectsCastShadowsOnTheFloor) {
  auto scene = SingleObject(scenes::Shape::kCube, false);
  scene.objects[0].position = {0, 0, 2.0};  // floating: its shadow falls apart from it
  renderer_->BeginScene(scene);
  const auto poses = PosesAt(PlacementTrajectory(scene), 0);
  std::vector<std::uint8_t> rgb, ids;
  renderer_->RenderRgb(poses, &rgb);
  renderer_->RenderLabels(poses, &ids, nullptr);
  const Camera& camera = renderer_->camera();
  // the shadow's centre: the cube's centre projected along the sun onto the floor
  Eigen::Vector3d sun = Eigen::Vector3d::Zero();
  for (const auto& l : scene.lights) {
    if (l.name == "sun") sun = l.position.normalized();
  }
  const Eigen::Vector3d centre = scene.objects[0].position;
  const Eigen::Vector3d shadow = centre - centre.z() / sun.z() * sun;
  const Eigen::Vector2d in = camera.Project(shadow).pixel;
  const Eigen::Vector2d out = camera.Project(shadow + Eigen::Vector3d(0, -3.5, 0)).pixel;
  auto luma = [&](const Eigen::Vector2d& p) {
    const int i = static_cast<int>(p.y()) * 256 + static_cast<int>(p.x());
    EXPECT_EQ(ids[i], 0) << "probe is not on the floor";
    return rgb[3 * i] + rgb[3 * i + 1] + rgb[3 * i + 2];
  };
  EXPECT_LT(luma(in), 0.8 * luma(out));
}

// Metal is shiny, rubber matte: the same red sphere has a much brighter highlight in metal and
// a different overall look.
TEST_F(RendererTest, MetalAndRubberLookDifferent) {
  std::vector<std::uint8_t> rgb[2], ids;
  for (int metal = 0; metal < 2; ++metal) {
    const auto scene = SingleObject(scenes::Shape::kSphere, metal == 1);
    renderer_->BeginScene(scene);
    const auto poses = PosesAt(PlacementTrajectory(scene), 0);
    renderer_->RenderRgb(poses, &rgb[metal]);
    renderer_->RenderLabels(poses, &ids, nullptr);
  }
  int max_luma[2] = {0, 0};
  double mean_diff = 0;
  int n = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] != 1) continue;
    for (int m = 0; m < 2; ++m) {
      max_luma[m] = std::max(max_luma[m], rgb[m][3 * i] + rgb[m][3 * i + 1] + rgb[m][3 * i + 2]);
    }
    mean_diff +=
        std::abs(rgb[1][3 * i] - rgb[0][3 * i]) + std::abs(rgb[1][3 * i + 1] - rgb[0][3 * i + 1]);
    ++n;
  }
  ASSERT_GT(n, 500);
  EXPECT_GT(max_luma[1], max_luma[0] + 120) << "metal highlight";
  EXPECT_GT(mean_diff / n, 20.0);
}

// Edge smoothing: a silhouette edge gets blended colours, the id buffer stays hard (exact ids).
TEST_F(RendererTest, RgbIsAntialiasedIdsAreNot) {
  const auto scene = SingleObject(scenes::Shape::kCube, false, {0.0, 0.0, 1.0});
  renderer_->BeginScene(scene);
  const auto poses = PosesAt(PlacementTrajectory(scene), 0);
  std::vector<std::uint8_t> rgb, ids;
  renderer_->RenderRgb(poses, &rgb);
  renderer_->RenderLabels(poses, &ids, nullptr);
  int blended = 0;
  for (int y = 1; y < 255; ++y) {
    for (int x = 1; x < 255; ++x) {
      const int i = y * 256 + x;
      if (ids[i] == ids[i + 1]) continue;  // an id edge between x and x+1
      // blue object vs grey floor: a blended pixel is neither, somewhere around the edge
      for (int j : {i - 1, i, i + 1, i + 2}) {
        const int r = rgb[3 * j], bl = rgb[3 * j + 2];
        if (bl - r > 15 && bl - r < 100) ++blended;
      }
    }
  }
  EXPECT_GT(blended, 10);
  for (auto id : ids) EXPECT_LE(id, 1);
}

TEST_F(RendererTest, SphereCentreProjectsOntoItsMaskCentroid) {
  const auto scene = SingleObject(scenes::Shape::kSphere, false);
  renderer_->BeginScene(scene);
  std::vector<std::uint8_t> ids;
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0, 0, 0.7), Eigen::Vector3d(2, -1, 3), Eigen::Vector3d(-3, 2.5, 0.7)}) {
    std::vector<Pose> poses(1);
    poses[0].position = p;
    poses[0].rotation =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
    renderer_->RenderLabels(poses, &ids, nullptr);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int n = 0;
    for (int y = 0; y < 256; ++y) {
      for (int x = 0; x < 256; ++x) {
        if (ids[y * 256 + x] == 1) {
          sum += Eigen::Vector2d(x + 0.5, y + 0.5);
          ++n;
        }
      }
    }
    ASSERT_GT(n, 100);
    // a sphere's image is an ellipse whose centre is not quite the centre's projection: allow
    // for that perspective offset (a fraction of a pixel here) within the 1 px budget
    const Eigen::Vector2d centroid = sum / n;
    EXPECT_LT((centroid - renderer_->camera().Project(p).pixel).norm(), 1.0) << p.transpose();
  }
}

TEST_F(RendererTest, DepthIsLinearCameraZAndZeroOnBackground) {
  auto scene = SingleObject(scenes::Shape::kCube, false);
  scene.camera.look_at = {0, 0, 6};  // tilt up: the top rows see the sky
  scene.camera.position = {9, -8, 2};
  renderer_->BeginScene(scene);
  const auto poses = PosesAt(PlacementTrajectory(scene), 0);
  std::vector<std::uint8_t> ids;
  std::vector<float> depth;
  renderer_->RenderLabels(poses, &ids, &depth);
  EXPECT_EQ(depth[0], 0.0f);  // top-left: sky
  EXPECT_EQ(ids[0], 0);
  // the bottom-left corner is floor, at the depth of its ray's floor hit
  const Camera& camera = renderer_->camera();
  const Ray ray = camera.RayThrough({3.5, 255.5});
  const Eigen::Vector3d floor = ray.origin - ray.origin.z() / ray.direction.z() * ray.direction;
  EXPECT_EQ(ids[255 * 256 + 3], 0);
  EXPECT_NEAR(depth[255 * 256 + 3], camera.WorldToCamera(floor).z(), 1e-4);
}

TEST_F(RendererTest, BadInputs) {
  auto scene = testing::MoviScene(2);
  renderer_->BeginScene(scene);
  std::vector<std::uint8_t> rgb;
  EXPECT_THAT([&] { renderer_->RenderRgb({}, &rgb); },
              ThrowsMessage<InputError>(HasSubstr("0 poses for")));
  scene.objects.resize(256, scene.objects[0]);
  EXPECT_THAT([&] { renderer_->BeginScene(scene); },
              ThrowsMessage<InputError>(HasSubstr("at most 255 objects")));
  scene = testing::MoviScene(2);
  scene.camera.width = 4096;
  EXPECT_THAT([&] { renderer_->BeginScene(scene); },
              ThrowsMessage<InputError>(HasSubstr("outside 1..2048")));
  scene = testing::MoviScene(2);
  scene.objects[0].shape = scenes::Shape::kMesh;
  EXPECT_THAT([&] { renderer_->BeginScene(scene); },
              ThrowsMessage<InputError>(HasSubstr("is not registered")));
  RenderOptions options;
  options.msaa_samples = 64;
  EXPECT_THAT([&] { Renderer(*context_, *meshes_, options); },
              ThrowsMessage<InputError>(HasSubstr("msaa_samples")));
  options = RenderOptions();
  options.floor_grid_pixels = -1;
  EXPECT_THAT([&] { Renderer(*context_, *meshes_, options); },
              ThrowsMessage<InputError>(HasSubstr("floor_grid_pixels")));
}

// The sunlit floor lit per vertex of the image-space grid (the default) against the same
// frames shaded per pixel: every open-floor pixel within two units of 8-bit colour.
TEST_F(RendererTest, GridLitFloorMatchesPerPixelFloor) {
  RenderOptions exact;
  exact.floor_grid_pixels = 0;
  Renderer per_pixel(*context_, *meshes_, exact);
  for (std::uint64_t seed : {4u, 9u}) {
    const auto scene = testing::MoviScene(seed);
    const auto poses = PosesAt(testing::SyntheticTrajectory(scene, 4), 3);
    std::vector<std::uint8_t> grid, pixel, ids;
    renderer_->BeginScene(scene);
    renderer_->RenderRgb(poses, &grid);
    renderer_->RenderLabels(poses, &ids, nullptr);
    per_pixel.BeginScene(scene);
    per_pixel.RenderRgb(poses, &pixel);
    ASSERT_EQ(grid.size(), pixel.size());
    int floor = 0, close = 0, worst = 0;
    for (int y = 1; y + 1 < 256; ++y) {
      for (int x = 1; x + 1 < 256; ++x) {
        // open floor: the pixel and its neighbours see the floor (no object edge to anti-alias)
        bool open = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) open = open && ids[(y + dy) * 256 + x + dx] == 0;
        if (!open) continue;
        ++floor;
        int diff = 0;
        for (int c = 0; c < 3; ++c) {
          const std::size_t i = (static_cast<std::size_t>(y) * 256 + x) * 3 + c;
          diff = std::max(diff, std::abs(grid[i] - pixel[i]));
        }
        worst = std::max(worst, diff);
        if (diff <= 2) ++close;
      }
    }
    EXPECT_GT(floor, 20000) << "seed " << seed;
    // shadow edges may fall on other samples of a pixel: allow a few pixels along them
    EXPECT_GE(close, 0.999 * floor) << "seed " << seed << ", worst " << worst;
    EXPECT_NE(grid, pixel) << "the grid path was not used";
  }
}

// A camera looking at the horizon sees floor points beyond the far plane: the renderer falls
// back to per-pixel floor shading, byte for byte the output of floor_grid_pixels = 0.
TEST_F(RendererTest, HorizonViewFallsBackToPerPixelFloor) {
  auto scene = testing::MoviScene(5);
  scene.camera.position = {12.0, 0.0, 1.0};
  scene.camera.look_at = {0.0, 0.0, 0.8};
  scene.camera.far_clip = 60.0;
  RenderOptions exact;
  exact.floor_grid_pixels = 0;
  Renderer per_pixel(*context_, *meshes_, exact);
  const auto poses = PosesAt(PlacementTrajectory(scene), 0);
  std::vector<std::uint8_t> fallback, pixel;
  renderer_->BeginScene(scene);
  renderer_->RenderRgb(poses, &fallback);
  per_pixel.BeginScene(scene);
  per_pixel.RenderRgb(poses, &pixel);
  EXPECT_EQ(fallback, pixel);
  // the top row is sky (background), the bottom row floor
  const std::uint8_t* top = &fallback[(0 * 256 + 128) * 3];
  EXPECT_EQ(top[0], 128);
  EXPECT_EQ(top[1], 128);
  const std::uint8_t* bottom = &fallback[(255 * 256 + 128) * 3];
  EXPECT_NE(bottom[1], 128);
}

}  // namespace
}  // namespace ft::render
