// The previews of the optional outputs: flow as colour, collision marks, and the flow video
// of a dataset made with --outputs all.
#include "preview/preview_overlays.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

#include "generator/generator.h"
#include "preview/preview.h"
#include "tests/support/temp_tree.h"

namespace ft::preview {
namespace {

namespace fs = std::filesystem;

TEST(PreviewOverlaysTest, FlowColourIsWhiteWhenStillSaturatedWhenFastBlackWhenUndefined) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> flow = {0, 0, 8, 0, -8, 0, nan, 0};  // 4 x 1 px
  EXPECT_EQ(generator::MaxFlowMagnitude(flow.data(), 4), 8.0);
  const cv::Mat bgr = FlowToBgr(flow.data(), 4, 1, 8.0);
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 3), cv::Vec3b(0, 0, 0));
  // +x and -x: saturated, opposite hues
  EXPECT_NE(bgr.at<cv::Vec3b>(0, 1), bgr.at<cv::Vec3b>(0, 2));
  for (int i : {1, 2}) {
    const cv::Vec3b c = bgr.at<cv::Vec3b>(0, i);
    EXPECT_EQ(std::min({c[0], c[1], c[2]}), 0) << i;
  }
  // the same colours in RGB order, for the viewer's pictures
  const Image8 rgb = generator::FlowToRgb(flow.data(), 4, 1, 8.0);
  ASSERT_EQ(rgb.channels, 3);
  ASSERT_EQ(rgb.pixels.size(), 12u);
  for (int i = 0; i < 4; ++i) {
    const cv::Vec3b c = bgr.at<cv::Vec3b>(0, i);
    EXPECT_EQ(rgb.pixels[3 * i], c[2]) << i;
    EXPECT_EQ(rgb.pixels[3 * i + 1], c[1]) << i;
    EXPECT_EQ(rgb.pixels[3 * i + 2], c[0]) << i;
  }
}

TEST(PreviewOverlaysTest, CollisionsAreMarkedForThreeFrames) {
  const OrderedJson events = {{"collisions",
                               {{{"frame", 4}, {"image_position", {20.0, 20.0}}},
                                {{"frame", 5}, {"image_position", nullptr}}}}};
  for (int frame : {3, 4, 6, 7}) {
    cv::Mat image(64, 64, CV_8UC3, cv::Scalar(0, 0, 0));
    MarkCollisions(events, frame, 1.0, &image);
    const bool marked = cv::countNonZero(image.reshape(1)) > 0;
    EXPECT_EQ(marked, frame >= 4 && frame <= 6) << "frame " << frame;
  }
}

TEST(PreviewOverlaysTest, ADatasetWithEveryOutputGetsAFlowVideo) {
  test_support::TempDir dir("preview_outputs");
  generator::GenerateConfig c;
  c.out = dir.path();
  c.split = "eval-id";
  c.scenes = 1;
  c.futures = 1;
  c.seed = 4;
  c.frames = dataset::FramesKept::kAll;
  c.resolution = 64;
  c.grid = 8;
  c.frames_per_future = 12;
  c.outputs = generator::ParseOutputs("all");
  generator::GenerateDataset(c);
  const PreviewFiles files = WritePreview(dir.path() / "eval-id" / "00000", dir.path() / "p", {});
  EXPECT_EQ(files.flow, dir.path() / "p" / "flow_f000.mp4");
  EXPECT_GT(fs::file_size(files.flow), 0u);
  EXPECT_GT(fs::file_size(files.video), 0u);
}

}  // namespace
}  // namespace ft::preview
