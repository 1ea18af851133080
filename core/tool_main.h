#pragma once
// The exit codes of every futuretracks tool, and the one place errors become them:
//   0  success
//   2  bad input: a flag, a file or folder of the user's that is malformed, cannot be read or
//      cannot be written (ft::InputError, ft::IoError, std::filesystem::filesystem_error)
//   1  internal error: a bug (ft::InternalError or any other exception)
//   128 + n  stopped by signal n (ft::Interrupted: SIGINT 130, SIGTERM 143; core/stop_signal.h)
// A tool's main parses its flags, then returns RunToolBody(tool, body): body runs, and an
// error is printed once as "<tool>: <message>" on stderr.
#include <functional>
#include <string>

namespace ft {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitInternalError = 1;
inline constexpr int kExitBadInput = 2;

// The exit-code paragraph every tool's --help ends with.
const char* ExitCodeHelp();

// Prints "<tool>: <message>" to stderr and returns `code`.
int ReportFailure(const std::string& tool, int code, const std::string& message);

// Runs body() and maps what it throws to an exit code (see above); body's own return value
// is passed through.
int RunToolBody(const std::string& tool, const std::function<int()>& body);

}  // namespace ft
