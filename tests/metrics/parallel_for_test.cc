#include "metrics/parallel_for.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace ft::metrics {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ParallelForTest, VisitsEveryIndexOnce) {
  for (int threads : {1, 2, 5, 0}) {
    std::vector<std::atomic<int>> hits(103);
    ParallelFor(103, threads, [&](std::int64_t i) { hits[i].fetch_add(1); });
    for (const auto& h : hits) EXPECT_EQ(h.load(), 1) << threads << " threads";
  }
  ParallelFor(0, 4, [](std::int64_t) { FAIL() << "no index expected"; });
}

TEST(ParallelForTest, RethrowsOnTheCaller) {
  for (int threads : {1, 3}) {
    EXPECT_THAT(
        [&] {
          ParallelFor(50, threads, [](std::int64_t i) {
            if (i == 7) throw std::runtime_error("index 7 failed");
          });
        },
        ThrowsMessage<std::runtime_error>(HasSubstr("index 7 failed")));
  }
}

TEST(ParallelForTest, ResolvesThreadCounts) {
  EXPECT_EQ(ResolveThreads(3), 3);
  EXPECT_GE(ResolveThreads(0), 1);
  EXPECT_GE(ResolveThreads(-2), 1);
}

}  // namespace
}  // namespace ft::metrics
