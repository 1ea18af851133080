#include "core/tool_main.h"

#include <cstdio>
#include <exception>
#include <filesystem>

#include "core/error.h"
#include "core/stop_signal.h"

namespace ft {

const char* ExitCodeHelp() {
  return "Exit codes: 0 success; 2 bad input (a flag, or a file or folder that is malformed or "
         "cannot be read or written); 1 internal error; 128 + n stopped by signal n (SIGINT 130, "
         "SIGTERM 143: the files in flight discarded, the same command resumes).";
}

int ReportFailure(const std::string& tool, int code, const std::string& message) {
  std::fprintf(stderr, "%s: %s\n", tool.c_str(), message.c_str());
  return code;
}

int RunToolBody(const std::string& tool, const std::function<int()>& body) {
  try {
    return body();
  } catch (const Interrupted& e) {
    return ReportFailure(tool, 128 + e.signal(), e.what());  // the shells' convention
  } catch (const InputError& e) {
    return ReportFailure(tool, kExitBadInput, e.what());
  } catch (const IoError& e) {
    return ReportFailure(tool, kExitBadInput, e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    return ReportFailure(tool, kExitBadInput, e.what());  // a user's path the system refused
  } catch (const std::exception& e) {
    return ReportFailure(tool, kExitInternalError, std::string("internal error: ") + e.what());
  }
}

}  // namespace ft
