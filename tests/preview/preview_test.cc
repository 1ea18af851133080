// generate-dataset preview: the trajectory picture and the video of one future, read through
// the dataset's manifest.
#include "preview/preview.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "core/png.h"
#include "generator/generator.h"
#include "tests/support/temp_tree.h"

namespace ft::preview {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(PreviewTest, WritesThePictureAndTheVideoOfAFuture) {
  test_support::TempDir dir("preview");
  generator::GenerateConfig c;
  c.out = dir.path();
  c.split = "eval-id";
  c.scenes = 1;
  c.futures = 2;
  c.seed = 4;
  c.frames = dataset::FramesKept::kAll;
  c.resolution = 64;
  c.grid = 8;
  c.frames_per_future = 6;
  generator::GenerateDataset(c);

  PreviewOptions o;
  o.future = 1;
  const PreviewFiles files = WritePreview(dir.path() / "eval-id" / "00000/", dir.path() / "p", o);
  EXPECT_EQ(files.trajectories, dir.path() / "p" / "trajectories_f001.png");
  EXPECT_EQ(files.video, dir.path() / "p" / "preview_f001.mp4");
  const Image8 still = ReadPng(files.trajectories);
  EXPECT_EQ(still.width, 64 * o.scale);
  EXPECT_EQ(still.height, 64 * o.scale);
  EXPECT_EQ(still.channels, 3);
  EXPECT_GT(fs::file_size(files.video), 0u);

  o.future = 2;
  EXPECT_THAT([&] { WritePreview(dir.path() / "eval-id" / "00000", dir.path() / "p", o); },
              ThrowsMessage<InputError>(HasSubstr("future 2 does not exist")));
  o.future = 0;
  EXPECT_THAT([&] { WritePreview(dir.path() / "eval-id" / "00007", dir.path() / "p", o); },
              ThrowsMessage<InputError>(HasSubstr("lists no scene '00007'")));
  EXPECT_THAT([&] { WritePreview(dir.path(), dir.path() / "p", o); },
              ThrowsMessage<InputError>(HasSubstr("is not a scene folder of a dataset")));
}

}  // namespace
}  // namespace ft::preview
