#pragma once
// The one fork-join loop of the code base: body runs for every index of [0, n) on a few worker
// threads, each with its own state (an engine, a renderer with its OSMesa context, a model).
//
// Determinism contract: callers give every index its own output slot and reduce the slots
// afterwards in index order, so results are bit-identical for any thread count.
// Failure contract: when a body throws, no further index is handed out and the exception of
// the lowest failing index seen is rethrown on the caller's thread once every worker stopped.
// Every worker's state is made before any index runs anywhere, so a state that cannot be made
// (no OSMesa, a bad checkpoint) fails the loop before any work is done.
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <optional>

namespace ft {

struct ParallelOptions {
  int threads = 0;  // worker threads; 0: the number of hardware threads
  // true: the caller's thread is worker 0. false: every worker is a new thread, so state
  // bound to a thread (an OSMesa context made current there) never lives on the caller's.
  bool use_caller_thread = true;
};

// The number of threads `requested` resolves to: requested if > 0, otherwise the number of
// hardware threads (at least 1).
int ResolveThreads(int requested);

// The number of workers a loop over n indices runs on: min(ResolveThreads(threads), n).
int WorkerCount(std::int64_t n, const ParallelOptions& options);

namespace detail {

// Shared by the workers of one loop: hands out indices, collects the first failure.
class WorkQueue {
 public:
  WorkQueue(std::int64_t n, int workers);
  ~WorkQueue();
  WorkQueue(const WorkQueue&) = delete;
  WorkQueue& operator=(const WorkQueue&) = delete;
  // Called by every worker once its state is made (or failed); returns false when any
  // worker's state failed, so no index runs.
  bool ArriveReady(bool ok);
  // The next unclaimed index, or -1 when none is left or a worker failed.
  std::int64_t Claim();
  // Records a failure of `index` (-1: making a worker's state).
  void Fail(std::int64_t index, std::exception_ptr error);
  // Rethrows the recorded failure, if any.
  void RethrowIfFailed();

 private:
  struct State;
  std::int64_t n_;
  int workers_;
  std::unique_ptr<State> state_;
};

// Runs fn(w) for w in [0, workers) on `workers` threads and joins them.
void RunWorkers(int workers, bool use_caller_thread, const std::function<void(int)>& fn);

}  // namespace detail

// Calls body(state_w, i) for every i in [0, n), where state_w = make_state(w) is made once per
// worker w on that worker's thread (and destroyed there). make_state's result is held in a
// std::optional; return a std::unique_ptr for types that cannot move.
template <typename MakeState, typename Body>
void ParallelForEach(std::int64_t n, const ParallelOptions& options, MakeState&& make_state,
                     Body&& body) {
  const int workers = WorkerCount(n, options);
  if (workers == 0) return;
  detail::WorkQueue queue(n, workers);
  detail::RunWorkers(workers, options.use_caller_thread, [&](int w) {
    std::optional<decltype(make_state(w))> state;
    try {
      state.emplace(make_state(w));
    } catch (...) {
      queue.Fail(-1, std::current_exception());
    }
    if (!queue.ArriveReady(state.has_value())) return;
    for (std::int64_t i = queue.Claim(); i >= 0; i = queue.Claim()) {
      try {
        body(*state, i);
      } catch (...) {
        queue.Fail(i, std::current_exception());
      }
    }
  });
  queue.RethrowIfFailed();
}

// Calls body(i) for every i in [0, n) on up to ResolveThreads(threads) threads, the caller's
// among them. One worker runs the indices in order on the caller's thread.
void ParallelFor(std::int64_t n, int threads, const std::function<void(std::int64_t)>& body);

}  // namespace ft
