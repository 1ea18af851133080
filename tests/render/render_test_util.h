#pragma once
// Shared helpers of the render tests: a suite-wide RolloutRenderer, sampled movi-a scenes and
// synthetic trajectories (poses made analytically, so the render tests do not depend on a
// physics backend).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "render/ray_cast.h"
#include "render/rollout_renderer.h"
#include "scenes/preset.h"
#include "scenes/scene_sampler.h"
#include "scenes/scene_spec.h"
#include "scenes/trajectory.h"

namespace ft::render::testing {

// A fixture whose test suite shares one RolloutRenderer (an OSMesa context current on the main
// thread), made before the suite's first test. Base: ::testing::Test or
// ::testing::TestWithParam<...>.
template <class Base>
class SharedRolloutRendererTest : public Base {
 protected:
  static void SetUpTestSuite() { renderer_ = new RolloutRenderer(); }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
  }
  static inline RolloutRenderer* renderer_ = nullptr;
};

inline scenes::SceneSpec MoviScene(std::uint64_t seed) {
  return scenes::SampleScene(scenes::PresetByName("movi-a"), seed);
}

// A rollout without physics: every object slides by `velocity` (m/s, in x/y, plus a fall to
// rest height), spins about a tilted axis, and is sampled at the scene's fps. Frame 0 is the
// scene's placement exactly. `phase` varies the motion between "futures".
inline scenes::Trajectory SyntheticTrajectory(const scenes::SceneSpec& scene, int frames,
                                              double phase = 0.0) {
  const int n = static_cast<int>(scene.objects.size());
  scenes::Trajectory trajectory(frames, n);
  for (int i = 0; i < n; ++i) {
    const auto& o = scene.objects[i];
    const double angle = 0.7 * i + phase;
    const Eigen::Vector3d velocity(std::cos(angle), std::sin(angle), 0.0);
    const Eigen::Vector3d axis = Eigen::Vector3d(std::sin(i + phase), 0.3, 1.0).normalized();
    const double rest = 0.5 * o.scale;
    for (int t = 0; t < frames; ++t) {
      const double s = t / scene.timing.fps;
      Eigen::Vector3d p = o.position + s * velocity;
      p.z() = std::max(rest, o.position.z() - 5.0 * s * s);
      const Eigen::Quaterniond q =
          Eigen::Quaterniond(Eigen::AngleAxisd(2.0 * s, axis)) * o.rotation;
      if (t == 0) {
        trajectory.SetPose(0, i, o.position, o.rotation);
      } else {
        trajectory.SetPose(t, i, p, q);
      }
    }
  }
  return trajectory;
}

// The consistency criteria for one rendered future: frame-0 tracks are the query grid, floor
// points stay put, and visible points carry their object's id in the mask and are the first
// surface hit along the camera ray through them.
inline void ExpectConsistent(const RolloutRenderer& renderer, const scenes::SceneSpec& scene,
                             const scenes::Trajectory& trajectory, const RenderedRollout& out) {
  const Tracks& tr = out.tracks;
  const int gx = tr.grid_x, gy = tr.grid_y, n = gx * gy, w = out.width;
  const TrackOptions& options = renderer.options().tracks;
  // frame-0 tracks are the grid exactly
  for (int y = 0; y < gy; ++y) {
    for (int x = 0; x < gx; ++x) {
      const Eigen::Vector2d g = QueryPosition(options, out.width, out.height, x, y);
      ASSERT_EQ(tr.xy[2 * (y * gx + x)], static_cast<float>(g.x()));
      ASSERT_EQ(tr.xy[2 * (y * gx + x) + 1], static_cast<float>(g.y()));
    }
  }
  // floor points are constant over time; visible points carry their object's id in the mask
  // at their projected pixel (>= 99.9%), and are the first surface hit along the camera ray
  // through their projection (an independent, exact check against the posed meshes); at the
  // pixel of every point inside the image the label pass shows the surface a pixel-centre ray
  // cast finds (the premise that visibility, decided by casts, agrees with the masks)
  const MeshLibrary meshes(renderer.options().mesh);
  const Camera& camera = renderer.camera();
  long visible = 0, mask_ok = 0, ray_ok = 0, looked_up = 0, label_ok = 0;
  for (int t = 0; t < tr.frames; ++t) {
    const SceneRayCaster caster(scene, meshes, PosesAt(trajectory, t));
    const auto& ids = out.frames[t].ids;
    const auto& depth = out.frames[t].depth;
    ASSERT_EQ(ids.size(), static_cast<std::size_t>(out.width) * out.height) << "frame " << t;
    for (int q = 0; q < n; ++q) {
      const float x = tr.xy[(t * n + q) * 2], y = tr.xy[(t * n + q) * 2 + 1];
      if (tr.query_objects[q] == 0 && t > 0) {
        ASSERT_EQ(x, tr.xy[2 * q]);
        ASSERT_EQ(y, tr.xy[2 * q + 1]);
      }
      const double px = std::floor(x), py = std::floor(y);
      if (px >= 0 && py >= 0 && px < out.width && py < out.height) {
        ++looked_up;
        const int pixel = static_cast<int>(py) * w + static_cast<int>(px);
        const RayHit hit = caster.Cast(camera.RayThrough({px + 0.5, py + 0.5}));
        const double z = hit.object == kNoHit ? 0.0 : camera.WorldToCamera(hit.world_point).z();
        label_ok += ids[pixel] == std::max(hit.object, 0) &&
                    std::abs(depth[pixel] - z) <= 1e-4 * std::max(z, 1.0);
      }
      if (!tr.visible[t * n + q]) continue;
      ++visible;
      const int pixel = static_cast<int>(py) * w + static_cast<int>(px);
      mask_ok += ids[pixel] == tr.query_objects[q];
      const RayHit hit = caster.Cast(camera.RayThrough({x, y}));
      ray_ok += hit.object == tr.query_objects[q];
    }
  }
  std::printf(
      "[consistency] %ld visible points: mask id agrees %.3f%%, first ray hit %.3f%%; label "
      "pass = pixel-centre cast at %.3f%% of %ld looked-up pixels\n",
      visible, 100.0 * mask_ok / std::max(visible, 1L), 100.0 * ray_ok / std::max(visible, 1L),
      100.0 * label_ok / std::max(looked_up, 1L), looked_up);
  ASSERT_GT(visible, n * tr.frames / 2);
  EXPECT_GE(mask_ok, 0.999 * visible);
  EXPECT_GE(ray_ok, 0.99 * visible);
  EXPECT_GE(label_ok, 0.999 * looked_up);
}

}  // namespace ft::render::testing
