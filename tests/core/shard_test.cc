// --shard i/N: parsing and which items a shard owns.
#include "core/shard.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace ft {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ShardTest, ParsesAndOwnsEveryNthItem) {
  const Shard s = ParseShard("1/3");
  EXPECT_EQ(s.index, 1);
  EXPECT_EQ(s.count, 3);
  EXPECT_FALSE(s.Owns(0));
  EXPECT_TRUE(s.Owns(1));
  EXPECT_TRUE(s.Owns(7));
  EXPECT_TRUE(Shard{}.Owns(5));  // the default owns everything
  // every item belongs to exactly one shard
  for (long long item = 0; item < 20; ++item) {
    int owners = 0;
    for (int i = 0; i < 4; ++i) owners += Shard{i, 4}.Owns(item) ? 1 : 0;
    EXPECT_EQ(owners, 1) << item;
  }
}

TEST(ShardTest, RefusesWhatIsNotIOfN) {
  for (const char* bad : {"3", "a/b", "1/2x", "-1/2", "2/2", "0/0"}) {
    EXPECT_THAT([&] { ParseShard(bad, "--shard"); },
                ThrowsMessage<InputError>(HasSubstr("--shard: expected")))
        << bad;
  }
}

}  // namespace
}  // namespace ft
