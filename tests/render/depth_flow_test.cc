// Depth and flow (render/depth_flow.h) against the exact ray casts and tracks of render/, on
// rollouts of every compiled-in engine. The images are 96 x 96 px with a 32 x 32 query grid,
// so every query point sits at a pixel centre ((gx + 0.5) * 3 = 3 gx + 1.5): the surface
// point under a query's pixel is the one its ray cast tracks.
#include "render/depth_flow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "render/rollout_renderer.h"
#include "render_test_util.h"
#include "scenes/preset.h"
#include "scenes/scene_sampler.h"
#include "sim/engine_registry.h"
#include "sim/future_rollout.h"

namespace ft::render {
namespace {

constexpr int kSize = 96, kGrid = 32, kCell = kSize / kGrid;

scenes::SceneSpec SmallScene(std::uint64_t seed) {
  scenes::PresetConfig config = scenes::PresetByName("movi-a");
  config.camera.width = config.camera.height = kSize;
  config.min_objects = 6;
  return scenes::SampleScene(config, seed);
}

// Frames `from` and `to` of `trajectory`, as a two-frame trajectory.
scenes::Trajectory TwoFrames(const scenes::Trajectory& trajectory, int from, int to) {
  scenes::Trajectory out(2, trajectory.objects());
  for (int i = 0; i < trajectory.objects(); ++i) {
    out.SetPose(0, i, trajectory.Position(from, i), trajectory.Rotation(from, i));
    out.SetPose(1, i, trajectory.Position(to, i), trajectory.Rotation(to, i));
  }
  return out;
}

class DepthFlowTest : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    RolloutRendererOptions options;
    options.tracks.grid_x = options.tracks.grid_y = kGrid;
    renderer_ = new RolloutRenderer(options);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
  }
  static inline RolloutRenderer* renderer_ = nullptr;
};

// For every frame pair (t, t + 1) and (t + 1, t): query points cast exactly at the first
// frame and tracked to the second; where a point is visible in both, the flow at its pixel is
// its track displacement (1e-3 px) and the depth there its exact distance from the camera
// centre (1e-4 m). Floor pixels have zero flow, and the pixels that show nothing infinite depth.
TEST_P(DepthFlowTest, FlowIsTheTrackDisplacementAndDepthTheRayDistance) {
  if (!sim::Engines().Contains(GetParam())) GTEST_SKIP() << GetParam() << " not compiled in";
  const auto engine = sim::MakeEngine(GetParam());
  long checked_flow = 0, checked_depth = 0, floor_pixels = 0;
  double worst_flow = 0, worst_depth = 0;
  for (std::uint64_t seed : {5u, 6u}) {
    const scenes::SceneSpec scene = SmallScene(seed);
    renderer_->BeginScene(scene);
    const sim::FutureRollout rollout = sim::RollOutFuture(*engine, scene, 1);
    const scenes::Trajectory& trajectory = rollout.trajectory;
    RenderedRollout out;
    renderer_->RenderRollout(trajectory, RgbFrames::kNone, &out);
    std::vector<LabelView> labels;
    for (const Frame& f : out.frames) labels.push_back(f.labels());
    DepthFlow df;
    ComputeDepthFlow(renderer_->camera(), trajectory, labels, true, true, &df);
    const Camera& camera = renderer_->camera();
    const std::size_t pixels = kSize * kSize;
    const int frames = trajectory.frames();

    for (int t = 0; t < frames; ++t) {
      for (std::size_t p = 0; p < pixels; ++p) {
        const float* fwd = &df.forward_flow[(t * pixels + p) * 2];
        const float* bwd = &df.backward_flow[(t * pixels + p) * 2];
        if (out.frames[t].depth[p] == 0.0f) {
          ASSERT_TRUE(std::isinf(df.depth[t * pixels + p]));
        }
        if (out.frames[t].ids[p] == 0) {
          ++floor_pixels;
          ASSERT_EQ(fwd[0], 0.0f);
          ASSERT_EQ(fwd[1], 0.0f);
          ASSERT_EQ(bwd[0], 0.0f);
          ASSERT_EQ(bwd[1], 0.0f);
        }
        if (t == frames - 1) ASSERT_EQ(fwd[0], 0.0f);
        if (t == 0) ASSERT_EQ(bwd[0], 0.0f);
      }
      for (int to : {t - 1, t + 1}) {
        if (to < 0 || to >= frames) continue;
        const scenes::Trajectory pair = TwoFrames(trajectory, t, to);
        const Tracks tracks = renderer_->ComputeTracks(pair, {out.frames[t], out.frames[to]});
        const QueryPoints& points = renderer_->FrameZeroQueryPoints(pair);
        const std::vector<float>& flow = to > t ? df.forward_flow : df.backward_flow;
        const int n = kGrid * kGrid;
        for (int q = 0; q < n; ++q) {
          if (!tracks.visible[q]) continue;
          const int i = (q % kGrid) * kCell + kCell / 2, j = (q / kGrid) * kCell + kCell / 2;
          const std::size_t p = static_cast<std::size_t>(j) * kSize + i;
          // the exact distance of the cast point
          const int object = points.object[q];
          const Eigen::Vector3d world =
              object > 0 ? Eigen::Vector3d(trajectory.Rotation(t, object - 1).normalized() *
                                               points.local[q] +
                                           trajectory.Position(t, object - 1))
                         : points.local[q];
          const double distance = (world - camera.position()).norm();
          const double depth_error = std::abs(df.depth[t * pixels + p] - distance);
          worst_depth = std::max(worst_depth, depth_error);
          ASSERT_LT(depth_error, 1e-4) << "frame " << t << " query " << q;
          ++checked_depth;
          if (!tracks.visible[n + q]) continue;
          const float* f = &flow[(t * pixels + p) * 2];
          const double dx = tracks.xy[2 * (n + q)] - tracks.xy[2 * q];
          const double dy = tracks.xy[2 * (n + q) + 1] - tracks.xy[2 * q + 1];
          const double flow_error = std::hypot(f[0] - dx, f[1] - dy);
          worst_flow = std::max(worst_flow, flow_error);
          ASSERT_LT(flow_error, 1e-3) << "frame " << t << " -> " << to << " query " << q;
          checked_flow += object > 0;
        }
      }
    }
  }
  std::printf(
      "[depth_flow] %s: %ld object flows (worst %.2e px), %ld depths (worst %.2e m), "
      "%ld floor pixels\n",
      GetParam().c_str(), checked_flow, worst_flow, checked_depth, worst_depth, floor_pixels);
  EXPECT_GT(checked_flow, 500);
  EXPECT_GT(floor_pixels, 0);
}

INSTANTIATE_TEST_SUITE_P(Engines, DepthFlowTest, ::testing::Values("bullet", "ode"),
                         [](const auto& info) { return info.param; });

// Forward then backward: a pixel of a cube face at frame t, moved by its forward flow, lands at
// q in frame t + 1; the backward flow of frame t + 1, interpolated bilinearly at q between
// four pixels of the same face, brings it back to the pixel centre (1e-3 px). Cubes only, so
// that faces are planar; synthetic motion (translation and rotation).
TEST_F(DepthFlowTest, ForwardThenBackwardReturnsToTheStart) {
  scenes::SceneSpec scene = SmallScene(9);
  for (auto& o : scene.objects) o.shape = scenes::Shape::kCube;
  renderer_->BeginScene(scene);
  const scenes::Trajectory trajectory = testing::SyntheticTrajectory(scene, 8);
  RenderedRollout out;
  renderer_->RenderRollout(trajectory, RgbFrames::kNone, &out);
  std::vector<LabelView> labels;
  for (const Frame& f : out.frames) labels.push_back(f.labels());
  DepthFlow df;
  ComputeDepthFlow(renderer_->camera(), trajectory, labels, false, true, &df);
  const Camera& camera = renderer_->camera();
  const std::size_t pixels = kSize * kSize;

  // the face (axis and side) of a cube's local point, or -1 near an edge
  auto face = [&](int t, int id, std::size_t p) {
    const int i = static_cast<int>(p % kSize), j = static_cast<int>(p / kSize);
    const Eigen::Vector3d world = camera.Unproject({i + 0.5, j + 0.5}, out.frames[t].depth[p]);
    const Eigen::Vector3d local = trajectory.Rotation(t, id - 1).normalized().inverse() *
                                  (world - trajectory.Position(t, id - 1));
    const double half = 0.5 * scene.objects[id - 1].scale;
    int axis = 0;
    local.cwiseAbs().maxCoeff(&axis);
    for (int k = 0; k < 3; ++k) {
      if (k != axis && std::abs(local[k]) > 0.9 * half) return -1;
    }
    return 2 * axis + (local[axis] > 0);
  };
  long checked = 0;
  double worst = 0;
  for (int t = 0; t + 1 < trajectory.frames(); ++t) {
    for (std::size_t p = 0; p < pixels; ++p) {
      const int id = out.frames[t].ids[p];
      if (id == 0) continue;
      const int f0 = face(t, id, p);
      if (f0 < 0) continue;
      const float* fwd = &df.forward_flow[(t * pixels + p) * 2];
      const double qx = p % kSize + 0.5 + fwd[0], qy = p / kSize + 0.5 + fwd[1];
      const int i0 = static_cast<int>(std::floor(qx - 0.5)),
                j0 = static_cast<int>(std::floor(qy - 0.5));
      if (i0 < 0 || j0 < 0 || i0 + 1 >= kSize || j0 + 1 >= kSize) continue;
      bool same = true;
      double back[2] = {0, 0};
      const double ax = qx - 0.5 - i0, ay = qy - 0.5 - j0;
      for (int dj = 0; dj < 2 && same; ++dj) {
        for (int di = 0; di < 2 && same; ++di) {
          const std::size_t r = static_cast<std::size_t>(j0 + dj) * kSize + i0 + di;
          same = out.frames[t + 1].ids[r] == id && face(t + 1, id, r) == f0;
          const double weight = (di ? ax : 1 - ax) * (dj ? ay : 1 - ay);
          back[0] += weight * df.backward_flow[((t + 1) * pixels + r) * 2];
          back[1] += weight * df.backward_flow[((t + 1) * pixels + r) * 2 + 1];
        }
      }
      if (!same) continue;
      const double error =
          std::hypot(qx + back[0] - (p % kSize + 0.5), qy + back[1] - (p / kSize + 0.5));
      worst = std::max(worst, error);
      ++checked;
      ASSERT_LT(error, 1e-3) << "frame " << t << " pixel " << p;
    }
  }
  std::printf("[depth_flow] round trip: %ld pixels, worst %.2e px\n", checked, worst);
  EXPECT_GT(checked, 300);
}

}  // namespace
}  // namespace ft::render
