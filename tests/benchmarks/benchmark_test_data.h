#pragma once
// Shared by the benchmark's tests: running the built tools as processes, a per-test temporary
// folder, and a tiny dataset made with the real generate-dataset (Bullet, 128 px, 16 x 16 grid).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <string>

namespace ft::benchmarks::testing {

struct ToolResult {
  int code = -1;
  std::string output;  // stdout + stderr
};

// Runs a shell command line, capturing stdout and stderr.
inline ToolResult RunCommand(const std::string& command) {
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  ToolResult r;
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf;
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe))
    r.output.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// build/bin/<tool> <args>.
inline ToolResult RunTool(const std::string& tool, const std::string& args) {
  return RunCommand(std::string(FT_BIN_DIR) + "/" + tool + " " + args);
}

// A fresh folder under the system temp dir named after the running test (removed first).
inline std::filesystem::path FreshTempDir(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = prefix + "_" + std::to_string(::getpid());
  if (info != nullptr) name += std::string("_") + info->test_suite_name() + "_" + info->name();
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Generates split eval-id (`scenes` x `futures`) and split train (`train` x 1) into `root`.
// Returns an empty string on success, else the tool's output.
inline std::string MakeTinyDataset(const std::filesystem::path& root, int scenes, int futures,
                                   int train) {
  const std::string common =
      " --engine bullet --seed 3 --resolution 128 --grid 16 --threads 2 --out '" + root.string() +
      "'";
  ToolResult a = RunTool("generate-dataset", "--split eval-id --frames first --scenes " +
                                                 std::to_string(scenes) + " --futures " +
                                                 std::to_string(futures) + common);
  if (a.code != 0) return a.output;
  ToolResult b = RunTool("generate-dataset", "--split train --scenes " + std::to_string(train) +
                                                 " --futures 1" + common);
  if (b.code != 0) return b.output;
  return "";
}

}  // namespace ft::benchmarks::testing
