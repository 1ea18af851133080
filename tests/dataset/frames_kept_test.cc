#include "dataset/frames_kept.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace ft::dataset {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(FramesKeptTest, NamesGoBothWays) {
  for (FramesKept f : {FramesKept::kAll, FramesKept::kFirst, FramesKept::kNone}) {
    EXPECT_EQ(FramesKeptFromName(FramesKeptName(f)), f);
  }
  EXPECT_STREQ(FramesKeptName(FramesKept::kFirst), "first");
}

TEST(FramesKeptTest, AnotherNameIsRefusedNamingTheFlagOrField) {
  EXPECT_THAT([] { FramesKeptFromName("some"); },
              ThrowsMessage<InputError>(HasSubstr("--frames: expected all, first or none, got "
                                                  "'some'")));
  EXPECT_THAT([] { FramesKeptFromName("All", "'d.json': splits['x'].config.frames"); },
              ThrowsMessage<InputError>(HasSubstr("'d.json': splits['x'].config.frames: expected "
                                                  "all, first or none, got 'All'")));
}

}  // namespace
}  // namespace ft::dataset
