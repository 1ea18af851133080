// Depth and flow (render/depth_flow.h) against the exact ray casts and tracks of render/, on
// rollouts of every compiled-in engine. The images are 96 x 96 px with a 32 x 32 query grid,
// so every query point sits at a pixel centre ((gx + 0.5) * 3 = 3 gx + 1.5): the surface
// point under a query's pixel is the one its ray cast tracks.
#include "render/depth_flow.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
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
  // The label buffers of `trajectory` (of the current scene), its depth and flow.
  static void Render(const scenes::Trajectory& trajectory, RenderedRollout* out, DepthFlow* df) {
    renderer_->RenderRollout(trajectory, {FrameSet::kNone, FrameSet::kAll}, out);
    std::vector<LabelView> labels;
    for (const Frame& f : out->frames) labels.push_back(f.labels());
    ComputeDepthFlow(renderer_->camera(), renderer_->scene(), renderer_->meshes(), trajectory,
                     labels, true, true, df);
  }
  static inline RolloutRenderer* renderer_ = nullptr;
};

// For every frame pair (t, t + 1) and (t + 1, t): query points cast exactly at the first
// frame and tracked to the second; where a point is visible, the depth at its pixel is its
// exact distance from the camera centre (the ray cast of the query, 1e-4 m: float32 storage),
// and where it is visible in both, the flow at its pixel is its track displacement (1e-3 px).
// Floor pixels have zero flow, and the pixels that show nothing infinite depth.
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
    DepthFlow df;
    Render(trajectory, &out, &df);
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
        const Tracks tracks = renderer_->ComputeTracks(pair);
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

// The homography through four point correspondences src[k] -> dst[k] (x, y px), applied to q.
Eigen::Vector2d HomographyThrough(const Eigen::Vector2d src[4], const Eigen::Vector2d dst[4],
                                  const Eigen::Vector2d& q) {
  // h = (h11, h12, h13, h21, h22, h23, h31, h32), h33 = 1
  Eigen::Matrix<double, 8, 8> a;
  Eigen::Matrix<double, 8, 1> b;
  for (int k = 0; k < 4; ++k) {
    const double x = src[k].x(), y = src[k].y(), u = dst[k].x(), v = dst[k].y();
    a.row(2 * k) << x, y, 1, 0, 0, 0, -u * x, -u * y;
    a.row(2 * k + 1) << 0, 0, 0, x, y, 1, -v * x, -v * y;
    b(2 * k) = u;
    b(2 * k + 1) = v;
  }
  const Eigen::Matrix<double, 8, 1> h = a.fullPivLu().solve(b);
  const double w = h(6) * q.x() + h(7) * q.y() + 1;
  return {(h(0) * q.x() + h(1) * q.y() + h(2)) / w, (h(3) * q.x() + h(4) * q.y() + h(5)) / w};
}

// Forward then backward: a pixel of a cube face at frame t, moved by its forward flow, lands at
// q in frame t + 1; the backward flow of frame t + 1 brings it back to the pixel centre
// (1e-3 px). On a planar face the backward map is a homography, which the backward flow of the
// four pixel centres around q (all on the same face) determines exactly; it is applied at q.
// Cubes only, so that faces are planar; synthetic motion (translation, rotation, a fall).
TEST_F(DepthFlowTest, ForwardThenBackwardReturnsToTheStart) {
  scenes::SceneSpec scene = SmallScene(9);
  for (auto& o : scene.objects) o.shape = scenes::Shape::kCube;
  renderer_->BeginScene(scene);
  const scenes::Trajectory trajectory = testing::SyntheticTrajectory(scene, 8);
  RenderedRollout out;
  DepthFlow df;
  Render(trajectory, &out, &df);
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
      Eigen::Vector2d src[4], dst[4];
      for (int k = 0; k < 4 && same; ++k) {
        const int i = i0 + k % 2, j = j0 + k / 2;
        const std::size_t r = static_cast<std::size_t>(j) * kSize + i;
        same = out.frames[t + 1].ids[r] == id && face(t + 1, id, r) == f0;
        const float* back = &df.backward_flow[((t + 1) * pixels + r) * 2];
        src[k] = {i + 0.5, j + 0.5};
        dst[k] = src[k] + Eigen::Vector2d(back[0], back[1]);
      }
      if (!same) continue;
      const Eigen::Vector2d start(p % kSize + 0.5, p / kSize + 0.5);
      const double error = (HomographyThrough(src, dst, {qx, qy}) - start).norm();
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
