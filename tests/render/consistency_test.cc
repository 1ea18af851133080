// The consistency criteria of rendered rollouts (render_test_util.h) on real rollouts of every
// compiled-in physics engine: tracks vs masks, floor points, frame-0 grid, and frame 0 identical
// across futures. Labelled slow (it simulates); an engine not compiled into this build is skipped.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "render/rollout_renderer.h"
#include "render_test_util.h"
#include "sim/engine_registry.h"
#include "sim/future_rollout.h"

namespace ft::render {
namespace {

using testing::ExpectConsistent;

class EngineConsistencyTest
    : public testing::SharedRolloutRendererTest<::testing::TestWithParam<std::string>> {};

TEST_P(EngineConsistencyTest, TracksMasksAndFrameZero) {
  if (!sim::Engines().Contains(GetParam())) GTEST_SKIP() << GetParam() << " not compiled in";
  const auto engine = sim::MakeEngine(GetParam());
  for (std::uint64_t seed : {21u, 22u}) {
    const auto scene = testing::MoviScene(seed);
    renderer_->BeginScene(scene);
    RenderedRollout first, out;
    for (int future = 0; future < 3; ++future) {
      const sim::FutureRollout rollout = sim::RollOutFuture(*engine, scene, future);
      renderer_->RenderRollout(rollout.trajectory, {FrameSet::kFirst, FrameSet::kAll}, &out);
      SCOPED_TRACE(GetParam() + " scene " + std::to_string(seed) + " future " +
                   std::to_string(future));
      ExpectConsistent(*renderer_, scene, rollout.trajectory, out);
      if (future == 0) {
        first = out;
      } else {
        EXPECT_EQ(out.frames[0].rgb, first.frames[0].rgb);
        EXPECT_EQ(out.frames[0].ids, first.frames[0].ids);
        EXPECT_TRUE(std::equal(first.tracks.xy.begin(), first.tracks.xy.begin() + 2 * 1024,
                               out.tracks.xy.begin()));
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Engines, EngineConsistencyTest, ::testing::Values("bullet", "ode"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace ft::render
