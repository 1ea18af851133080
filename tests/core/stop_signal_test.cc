// Stopping on SIGINT and SIGTERM: the first signal sets the flag and the parallel loop ends with
// ft::Interrupted (on one worker and on several), which says how to resume; a second signal
// ends the process at once. Each case runs in a death-test child, whose handlers and flag are
// its own.
#include "core/stop_signal.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "core/parallel_for.h"

namespace {

using ::testing::HasSubstr;

// Runs a loop of 1000 indices on `threads` workers, raising `signal` at index 10; exits 0 when
// the loop ended with ft::Interrupted for that signal before running every index.
[[noreturn]] void StopALoop(int threads, int signal) {
  ft::InstallStopHandlers();
  std::atomic<int> ran{0};
  try {
    ft::ParallelFor(1000, threads, [&](std::int64_t i) {
      if (i == 10) ::raise(signal);
      // the later indices wait for the flag: on a loaded machine the worker given index 10
      // could otherwise be descheduled while the others run every index that is left
      while (i > 10 && ft::StopSignal() == 0) std::this_thread::yield();
      ran.fetch_add(1);
    });
  } catch (const ft::Interrupted& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::exit(e.signal() == signal && ft::StopSignal() == signal && ran.load() < 1000 ? 0 : 3);
  }
  std::exit(4);
}

TEST(StopSignalDeathTest, SigtermStopsALoopOnOneWorker) {
  EXPECT_EXIT(StopALoop(1, SIGTERM), ::testing::ExitedWithCode(0),
              "stopped by SIGTERM: the files in flight were discarded.*run the same command "
              "again to resume");
}

TEST(StopSignalDeathTest, SigintStopsALoopOnSeveralWorkers) {
  EXPECT_EXIT(StopALoop(3, SIGINT), ::testing::ExitedWithCode(0), "stopped by SIGINT");
}

TEST(StopSignalDeathTest, ASecondSignalEndsTheProcessAtOnce) {
  EXPECT_EXIT(
      {
        ft::InstallStopHandlers();
        ::raise(SIGINT);
        if (ft::StopSignal() != SIGINT) std::exit(3);
        ::raise(SIGINT);
        std::exit(0);  // not reached: the second Ctrl-C ends the process
      },
      ::testing::KilledBySignal(SIGINT), "");
}

TEST(StopSignalTest, WithoutASignalNothingStops) {
  EXPECT_EQ(ft::StopSignal(), 0);
  EXPECT_NO_THROW(ft::ThrowIfStopRequested());
  int ran = 0;
  ft::ParallelFor(5, 1, [&](std::int64_t) { ++ran; });
  EXPECT_EQ(ran, 5);
  EXPECT_THAT(ft::Interrupted(SIGTERM).what(), HasSubstr("stopped by SIGTERM"));
}

}  // namespace
