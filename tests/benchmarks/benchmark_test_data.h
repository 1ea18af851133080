#pragma once
// Shared by the benchmark's tests: running the built tools as processes, a per-test temporary
// folder (tests/support), and a tiny dataset made with the real generate-dataset (Bullet,
// 128 px, 16 x 16 grid).
#include <filesystem>
#include <string>

#include "tests/support/subprocess.h"
#include "tests/support/temp_tree.h"

namespace ft::benchmarks::testing {

using ::ft::test_support::FreshTempDir;
using ::ft::testing::ToolResult;

// Runs a shell command line, capturing stdout and stderr.
inline ToolResult RunCommand(const std::string& command) {
  return ::ft::testing::RunShell(command + " 2>&1");
}

// build/bin/<tool> <args>, capturing stdout and stderr.
inline ToolResult RunTool(const std::string& tool, const std::string& args) {
  return ::ft::testing::RunBuiltTool(tool, args);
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
