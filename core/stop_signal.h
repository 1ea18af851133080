#pragma once
// Stopping a run cleanly on SIGINT and SIGTERM (what a terminal's Ctrl-C and a scheduler's
// preemption or `scancel` send): the first signal only sets a flag; every loop of
// core/parallel_for.h hands out no further index once it is set and ends with ft::Interrupted,
// whose unwinding discards the files in flight (a scene's staging folder, temporaries) and
// releases the writer's lock; ft::RunToolBody (core/tool_main.h) then says the run can be
// resumed and exits with 128 + the signal's number. A second signal ends the process at once,
// by the signal's default action.
#include <string>

#include "core/error.h"

namespace ft {

// A run stopped by signal `signal()`; what() says that running the same command resumes it.
class Interrupted : public Error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Installs the handlers of SIGINT and SIGTERM (a tool's main, once, before any work).
void InstallStopHandlers();

// The signal that asked the run to stop, 0 when none did.
int StopSignal();

// Throws ft::Interrupted when a stop was asked for.
void ThrowIfStopRequested();

}  // namespace ft
