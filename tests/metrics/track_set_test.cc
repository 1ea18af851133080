#include "metrics/track_set.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace ft::metrics {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(TrackSetViewTest, StridesFollowTheKTGyGx2Layout) {
  std::vector<float> data(2 * 3 * 4 * 5 * 2);
  const TrackSetView v{data.data(), 2, 3, 4, 5};
  EXPECT_EQ(v.NumPoints(), 20);
  EXPECT_EQ(v.FrameStride(), 40);
  EXPECT_EQ(v.SampleStride(), 120);
  EXPECT_EQ(v.NumFloats(), 240);
  EXPECT_EQ(v.Sample(1), data.data() + 120);
  EXPECT_EQ(v.Frame(1, 2), data.data() + 120 + 80);
}

TEST(TrackSetViewTest, ChecksNameTheCallerAndTheProblem) {
  std::vector<float> data(2 * 3 * 4 * 5 * 2);
  const TrackSetView v{data.data(), 2, 3, 4, 5};
  EXPECT_NO_THROW(CheckTrackSet(v, "x", 2, 3));
  EXPECT_THAT(
      [&] { CheckTrackSet(v, "metrics::Foo()", 1, 16); },
      ThrowsMessage<ft::InputError>(HasSubstr("metrics::Foo(): has 3 frames, needs at least 16")));
  EXPECT_THAT([&] { CheckTrackSet(v, "f", 3); },
              ThrowsMessage<ft::InputError>(HasSubstr("has 2 samples")));
  EXPECT_THAT(
      [&] {
        CheckTrackSet(TrackSetView{nullptr, 1, 1, 1, 1}, "f");
      },
      ThrowsMessage<ft::InputError>(HasSubstr("null track data")));
  const TrackSetView other{data.data(), 1, 3, 5, 4};
  EXPECT_NO_THROW(CheckSameGrid(v, TrackSetView{data.data(), 1, 3, 4, 5}, "f"));
  EXPECT_THAT([&] { CheckSameGrid(v, other, "f"); },
              ThrowsMessage<ft::InputError>(HasSubstr("[3, 4, 5] vs [3, 5, 4]")));
}

}  // namespace
}  // namespace ft::metrics
