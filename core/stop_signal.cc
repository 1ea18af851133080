#include "core/stop_signal.h"

#include <signal.h>
#include <string.h>

#include <atomic>

namespace ft {

namespace {

std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler sets it: must be lock-free");

// The first signal asks for a stop; a second one (either) ends the process at once.
void OnStopSignal(int signal) {
  int none = 0;
  if (!g_stop_signal.compare_exchange_strong(none, signal)) {
    ::signal(signal, SIG_DFL);
    ::raise(signal);
  }
}

std::string SignalName(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "signal " + std::to_string(signal);
  }
}

}  // namespace

Interrupted::Interrupted(int signal)
    : Error("stopped by " + SignalName(signal) +
            ": the files in flight were discarded, the finished ones kept; run the same command "
            "again to resume"),
      signal_(signal) {}

void InstallStopHandlers() {
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (const int signal : {SIGINT, SIGTERM}) ::sigaction(signal, &action, nullptr);
}

int StopSignal() { return g_stop_signal.load(std::memory_order_relaxed); }

void ThrowIfStopRequested() {
  if (const int signal = StopSignal()) throw Interrupted(signal);
}

}  // namespace ft
