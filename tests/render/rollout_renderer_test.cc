#include "render/rollout_renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <thread>

#include "core/error.h"
#include "render/ray_cast.h"
#include "render_test_util.h"

namespace ft::render {
namespace {

using testing::ExpectConsistent;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr int kT = 24;

class RolloutRendererTest : public testing::SharedRolloutRendererTest<::testing::Test> {};

// The passes choose which frames get RGB and which label buffers (with or without camera z);
// a frame's pictures are the same bytes whatever else is rendered, and the tracks and their
// visibility (ray cast, not rendered) are the same bytes whatever is rendered.
TEST_F(RolloutRendererTest, PassesSelectWhatIsRenderedAndNeverChangeTheBytes) {
  const auto scene = testing::MoviScene(5);
  const auto trajectory = testing::SyntheticTrajectory(scene, 4);
  renderer_->BeginScene(scene);
  RenderedRollout reference;
  renderer_->RenderRollout(trajectory, {FrameSet::kAll, FrameSet::kAll, true}, &reference);
  const FrameSet sets[] = {FrameSet::kAll, FrameSet::kFirst, FrameSet::kNone};
  auto selects = [](FrameSet set, int t) {
    return set == FrameSet::kAll || (set == FrameSet::kFirst && t == 0);
  };
  RenderedRollout out;
  for (bool label_depth : {false, true}) {
    for (FrameSet rgb : sets) {
      for (FrameSet labels : sets) {
        SCOPED_TRACE(std::to_string(static_cast<int>(rgb)) + "/" +
                     std::to_string(static_cast<int>(labels)) + "/" + std::to_string(label_depth));
        renderer_->BeginScene(scene);  // no frame-0 cache from the run before
        renderer_->RenderRollout(trajectory, {rgb, labels, label_depth}, &out);
        ASSERT_EQ(out.frames.size(), 4u);
        for (int t = 0; t < 4; ++t) {
          const Frame& f = out.frames[t];
          const bool has_depth = selects(labels, t) && label_depth;
          EXPECT_EQ(f.rgb.size(), selects(rgb, t) ? 256u * 256 * 3 : 0u);
          EXPECT_EQ(f.ids.size(), selects(labels, t) ? 256u * 256 : 0u);
          EXPECT_EQ(f.depth.size(), has_depth ? 256u * 256 : 0u);
          if (!f.rgb.empty()) EXPECT_EQ(f.rgb, reference.frames[t].rgb) << "frame " << t;
          if (!f.ids.empty()) EXPECT_EQ(f.ids, reference.frames[t].ids) << "frame " << t;
          if (has_depth) EXPECT_EQ(f.depth, reference.frames[t].depth) << "frame " << t;
        }
        EXPECT_EQ(out.tracks.frames, 4);
        EXPECT_EQ(out.tracks.xy, reference.tracks.xy);
        EXPECT_EQ(out.tracks.visible, reference.tracks.visible);
        EXPECT_EQ(out.tracks.query_objects, reference.tracks.query_objects);
      }
    }
  }
}

// Frame 0 comes from the per-scene cache for later futures: a cache filled without camera z
// still gives it to a caller that asks for it.
TEST_F(RolloutRendererTest, FrameZeroCacheGivesCameraZWhenAskedLater) {
  const auto scene = testing::MoviScene(5);
  const auto trajectory = testing::SyntheticTrajectory(scene, 3);
  renderer_->BeginScene(scene);
  RenderedRollout without, with, reference;
  renderer_->RenderRollout(trajectory, {FrameSet::kFirst, FrameSet::kFirst, false}, &without);
  EXPECT_TRUE(without.frames[0].depth.empty());
  renderer_->RenderRollout(trajectory, {FrameSet::kFirst, FrameSet::kFirst, true}, &with);
  renderer_->BeginScene(scene);
  renderer_->RenderRollout(trajectory, {FrameSet::kFirst, FrameSet::kFirst, true}, &reference);
  ASSERT_EQ(with.frames[0].depth.size(), 256u * 256);
  EXPECT_EQ(with.frames[0].depth, reference.frames[0].depth);
  EXPECT_EQ(with.frames[0].ids, without.frames[0].ids);
}

TEST_F(RolloutRendererTest, TracksAndMasksAreConsistentOnSyntheticRollouts) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto scene = testing::MoviScene(seed);
    const auto trajectory = testing::SyntheticTrajectory(scene, kT, 0.1 * seed);
    renderer_->BeginScene(scene);
    RenderedRollout out;
    renderer_->RenderRollout(trajectory, {FrameSet::kNone, FrameSet::kAll}, &out);
    SCOPED_TRACE("scene " + std::to_string(seed));
    ExpectConsistent(*renderer_, scene, trajectory, out);
  }
}

// Frame 0 (image, mask, tracks, visibility) is the same for every future of a scene, whether
// it comes from the per-scene cache or is rendered afresh.
TEST_F(RolloutRendererTest, FrameZeroIsIdenticalAcrossFutures) {
  const auto scene = testing::MoviScene(7);
  renderer_->BeginScene(scene);
  RenderedRollout a, b, c;
  renderer_->RenderRollout(testing::SyntheticTrajectory(scene, 6, 0.0),
                           {FrameSet::kFirst, FrameSet::kAll}, &a);
  renderer_->RenderRollout(testing::SyntheticTrajectory(scene, 6, 1.0),
                           {FrameSet::kFirst, FrameSet::kAll}, &b);
  renderer_->BeginScene(scene);  // drops the cache
  renderer_->RenderRollout(testing::SyntheticTrajectory(scene, 6, 2.0),
                           {FrameSet::kAll, FrameSet::kAll}, &c);
  for (const RenderedRollout* o : {&b, &c}) {
    EXPECT_EQ(o->frames[0].rgb, a.frames[0].rgb);
    EXPECT_EQ(o->frames[0].ids, a.frames[0].ids);
    EXPECT_EQ(o->tracks.query_objects, a.tracks.query_objects);
    const std::size_t n = 32 * 32;
    EXPECT_TRUE(std::equal(a.tracks.xy.begin(), a.tracks.xy.begin() + 2 * n, o->tracks.xy.begin()));
    EXPECT_TRUE(std::equal(a.tracks.visible.begin(), a.tracks.visible.begin() + n,
                           o->tracks.visible.begin()));
  }
  // later frames differ between the futures
  EXPECT_NE(a.frames[5].ids, b.frames[5].ids);
}

// Each worker thread owns a RolloutRenderer; output bytes do not depend on the thread.
TEST_F(RolloutRendererTest, ThreadsGiveIdenticalBytes) {
  const auto scene = testing::MoviScene(9);
  const auto trajectory = testing::SyntheticTrajectory(scene, 6);
  renderer_->BeginScene(scene);
  RenderedRollout reference;
  renderer_->RenderRollout(trajectory, {FrameSet::kAll, FrameSet::kAll}, &reference);
  RenderedRollout outs[2];
  std::thread threads[2];
  for (int i = 0; i < 2; ++i) {
    threads[i] = std::thread([&, i] {
      RolloutRenderer local;
      local.BeginScene(scene);
      local.RenderRollout(trajectory, {FrameSet::kAll, FrameSet::kAll}, &outs[i]);
    });
  }
  for (auto& t : threads) t.join();
  for (const auto& o : outs) {
    for (int t = 0; t < 6; ++t) {
      EXPECT_EQ(o.frames[t].rgb, reference.frames[t].rgb) << "frame " << t;
      EXPECT_EQ(o.frames[t].ids, reference.frames[t].ids) << "frame " << t;
    }
    EXPECT_EQ(o.tracks.xy, reference.tracks.xy);
    EXPECT_EQ(o.tracks.visible, reference.tracks.visible);
  }
}

TEST_F(RolloutRendererTest, BadInputs) {
  auto scene = testing::MoviScene(2);
  RenderedRollout out;
  renderer_->BeginScene(scene);
  EXPECT_THAT(
      [&] {
        renderer_->RenderRollout(scenes::Trajectory(1, scene.objects.size()),
                                 {FrameSet::kAll, FrameSet::kAll}, &out);
      },
      ThrowsMessage<InputError>(HasSubstr("T >= 2")));
  EXPECT_THAT(
      [&] {
        renderer_->RenderRollout(scenes::Trajectory(4, 1 + scene.objects.size()),
                                 {FrameSet::kAll, FrameSet::kAll}, &out);
      },
      ThrowsMessage<InputError>(HasSubstr("trajectory has")));
  scene.camera.width = scene.camera.height = 250;  // 32 does not divide 250
  EXPECT_THAT([&] { renderer_->BeginScene(scene); },
              ThrowsMessage<InputError>(HasSubstr("does not divide the resolution 250x250")));
  scene.camera.width = scene.camera.height = 4096;
  EXPECT_THAT([&] { renderer_->BeginScene(scene); },
              ThrowsMessage<InputError>(HasSubstr("outside 1..2048")));
  EXPECT_THAT(
      [&] {
        renderer_->RenderRollout(testing::SyntheticTrajectory(scene, 4),
                                 {FrameSet::kAll, FrameSet::kAll}, &out);
      },
      ThrowsMessage<InputError>(HasSubstr("call BeginScene() first")));
}

}  // namespace
}  // namespace ft::render
