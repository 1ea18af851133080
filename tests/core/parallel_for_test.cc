#include "core/parallel_for.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace ft {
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

// Each worker's state is made and destroyed on that worker's thread, and every index sees the
// state of the thread it runs on.
struct ThreadBound {
  std::thread::id owner = std::this_thread::get_id();
  std::atomic<int>* destroyed_elsewhere;
  explicit ThreadBound(std::atomic<int>* d) : destroyed_elsewhere(d) {}
  ~ThreadBound() {
    if (owner != std::this_thread::get_id()) destroyed_elsewhere->fetch_add(1);
  }
};

TEST(ParallelForTest, PerWorkerStateLivesOnItsThread) {
  for (bool use_caller : {true, false}) {
    std::atomic<int> destroyed_elsewhere{0}, made{0};
    std::mutex mu;
    std::set<std::thread::id> threads_seen, state_threads;
    std::vector<int> slot(64, -1);
    ParallelForEach(
        64, ParallelOptions{3, use_caller},
        [&](int) {
          made.fetch_add(1);
          std::lock_guard<std::mutex> lock(mu);
          state_threads.insert(std::this_thread::get_id());
          return std::make_unique<ThreadBound>(&destroyed_elsewhere);
        },
        [&](std::unique_ptr<ThreadBound>& state, std::int64_t i) {
          EXPECT_EQ(state->owner, std::this_thread::get_id());
          std::lock_guard<std::mutex> lock(mu);
          threads_seen.insert(std::this_thread::get_id());
          slot[i] = static_cast<int>(i) * 2;
        });
    EXPECT_EQ(made.load(), 3);
    EXPECT_EQ(destroyed_elsewhere.load(), 0);
    EXPECT_EQ(state_threads.size(), 3u);
    EXPECT_EQ(state_threads.count(std::this_thread::get_id()), use_caller ? 1u : 0u)
        << "use_caller_thread " << use_caller;
    if (!use_caller) EXPECT_EQ(threads_seen.count(std::this_thread::get_id()), 0u);
    for (int i = 0; i < 64; ++i) EXPECT_EQ(slot[i], 2 * i);
  }
}

TEST(ParallelForTest, AStateThatCannotBeMadeRunsNoIndex) {
  std::atomic<int> ran{0};
  EXPECT_THAT(
      [&] {
        ParallelForEach(
            100, ParallelOptions{3, false},
            [](int w) {
              if (w == 2) throw std::runtime_error("no context on worker 2");
              return w;
            },
            [&](int, std::int64_t) { ran.fetch_add(1); });
      },
      ThrowsMessage<std::runtime_error>(HasSubstr("no context on worker 2")));
  EXPECT_EQ(ran.load(), 0);
}

TEST(ParallelForTest, TheLowestFailingIndexWins) {
  // one worker claims in order, so index 3 fails first and stops the loop
  EXPECT_THAT(
      [&] {
        ParallelForEach(
            10, ParallelOptions{1, false}, [](int) { return 0; },
            [](int, std::int64_t i) {
              if (i >= 3) throw std::runtime_error("index " + std::to_string(i));
            });
      },
      ThrowsMessage<std::runtime_error>(HasSubstr("index 3")));
}

TEST(ParallelForTest, WorkerCountNeverExceedsTheIndices) {
  EXPECT_EQ(WorkerCount(0, {4, true}), 0);
  EXPECT_EQ(WorkerCount(2, {4, true}), 2);
  EXPECT_EQ(WorkerCount(9, {4, false}), 4);
}

}  // namespace
}  // namespace ft
