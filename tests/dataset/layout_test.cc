// The dataset layout (docs/format.md): every path the generator writes and the readers open.
#include "dataset/layout.h"

#include <gtest/gtest.h>

namespace ft::dataset {
namespace {

TEST(LayoutTest, PathsFollowTheFormat) {
  const std::filesystem::path root = "/data/ds";
  EXPECT_EQ(SceneId(0), "00000");
  EXPECT_EQ(SceneId(42), "00042");
  EXPECT_EQ(SceneId(123456), "123456");
  EXPECT_EQ(ManifestPath(root), "/data/ds/dataset.json");
  EXPECT_EQ(ShardManifestPath(root, 1, 4), "/data/ds/dataset.shard-1-of-4.json");
  EXPECT_EQ(SplitDir(root, "eval-id"), "/data/ds/eval-id");
  EXPECT_EQ(SceneDir(root, "eval-id", "00003"), "/data/ds/eval-id/00003");
  EXPECT_EQ(SceneStagingDir(root, "train", "00003"), "/data/ds/train/.00003.staging");
  EXPECT_EQ(SceneRecordPath(root, "train", "00003"), "/data/ds/train/.00003.record.json");
  EXPECT_EQ(DefaultViewerDir(root, "eval-id"), "/data/ds/eval-id.view");
  EXPECT_EQ(DefaultViewerDir(root, "eval-id") / kViewerPage, "/data/ds/eval-id.view/index.html");
  EXPECT_EQ(FutureFramesDir(7), "frames/f007");
  EXPECT_EQ(FrameRgbPath(0, 1), "frames/f000/rgb_00001.png");
  EXPECT_EQ(FrameMaskPath(12, 23), "frames/f012/mask_00023.png");
  EXPECT_EQ(FutureDepthPath(7), "frames/f007/depth.npy");
  EXPECT_EQ(FutureForwardFlowPath(7), "frames/f007/forward_flow.npy");
  EXPECT_EQ(FutureBackwardFlowPath(7), "frames/f007/backward_flow.npy");
  EXPECT_EQ(FutureEventsPath(7), "frames/f007/events.json");
}

TEST(LayoutTest, ShardManifestNames) {
  EXPECT_TRUE(IsShardManifestName("dataset.shard-0-of-2.json"));
  EXPECT_FALSE(IsShardManifestName("dataset.json"));
  EXPECT_FALSE(IsShardManifestName("dataset.shard-.json"));
  EXPECT_FALSE(IsShardManifestName("dataset.shard-0-of-2.json.tmp"));
}

}  // namespace
}  // namespace ft::dataset
