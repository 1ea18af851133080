#include "core/parallel_for.h"

#include <algorithm>
#include <condition_variable>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "core/stop_signal.h"

namespace ft {

int ResolveThreads(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

int WorkerCount(std::int64_t n, const ParallelOptions& options) {
  if (n <= 0) return 0;
  return static_cast<int>(std::min<std::int64_t>(ResolveThreads(options.threads), n));
}

namespace detail {

struct WorkQueue::State {
  std::mutex mu;
  std::condition_variable ready_cv;
  int arrived = 0;
  bool any_failed_to_start = false;
  std::int64_t next = 0;
  bool failed = false;
  std::int64_t error_index = std::numeric_limits<std::int64_t>::max();
  std::exception_ptr error;
};

WorkQueue::WorkQueue(std::int64_t n, int workers)
    : n_(n), workers_(workers), state_(std::make_unique<State>()) {}

WorkQueue::~WorkQueue() = default;

bool WorkQueue::ArriveReady(bool ok) {
  std::unique_lock<std::mutex> lock(state_->mu);
  if (!ok) state_->any_failed_to_start = true;
  if (++state_->arrived == workers_) state_->ready_cv.notify_all();
  state_->ready_cv.wait(lock, [&] { return state_->arrived == workers_; });
  return !state_->any_failed_to_start;
}

std::int64_t WorkQueue::Claim() {
  std::lock_guard<std::mutex> lock(state_->mu);
  if (state_->failed || state_->next >= n_) return -1;
  // a stop asked for by a signal (core/stop_signal.h): no further index, the loop ends with
  // ft::Interrupted (unless an index before this one failed)
  if (const int signal = StopSignal()) {
    state_->failed = true;
    if (state_->next < state_->error_index) {
      state_->error_index = state_->next;
      state_->error = std::make_exception_ptr(Interrupted(signal));
    }
    return -1;
  }
  return state_->next++;
}

void WorkQueue::Fail(std::int64_t index, std::exception_ptr error) {
  std::lock_guard<std::mutex> lock(state_->mu);
  state_->failed = true;
  if (index < state_->error_index) {
    state_->error_index = index;
    state_->error = std::move(error);
  }
}

void WorkQueue::RethrowIfFailed() {
  if (state_->error) std::rethrow_exception(state_->error);
}

void RunWorkers(int workers, bool use_caller_thread, const std::function<void(int)>& fn) {
  const int first_thread = use_caller_thread ? 1 : 0;
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(workers));
  for (int w = first_thread; w < workers; ++w) pool.emplace_back(fn, w);
  if (use_caller_thread) fn(0);
  for (auto& t : pool) t.join();
}

}  // namespace detail

void ParallelFor(std::int64_t n, int threads, const std::function<void(std::int64_t)>& body) {
  // one worker: the indices in order on the caller's thread, no thread start-up cost
  if (WorkerCount(n, {threads, true}) == 1) {
    for (std::int64_t i = 0; i < n; ++i) {
      ThrowIfStopRequested();
      body(i);
    }
    return;
  }
  ParallelForEach(
      n, ParallelOptions{threads, true}, [](int) { return 0; },
      [&](int, std::int64_t i) { body(i); });
}

}  // namespace ft
