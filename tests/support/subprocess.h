#pragma once
// Runs a built tool as a user would, for the command-line tests.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace ft::testing {

struct ToolResult {
  int code;            // exit status, -1 if the tool did not exit normally
  std::string output;  // stdout + stderr
};

// Runs `FT_BIN_DIR/<tool> <args>` through the shell and collects its output.
inline ToolResult RunBuiltTool(const std::string& tool, const std::string& args) {
  const std::string cmd = std::string(FT_BIN_DIR) + "/" + tool + " " + args + " 2>&1";
  std::FILE* pipe = ::popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace ft::testing
