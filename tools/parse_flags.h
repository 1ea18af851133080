#pragma once
// How every tool ends when its command line does not lead to work (core/tool_main.h).
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "core/tool_main.h"

namespace ft::tools {

// Parses argv into `app`. Returns the exit code to end with when parsing ends the program:
// --help and --version print and give 0; a bad flag prints "<tool>: <message> (see --help)"
// and gives 2. nullopt: go on.
inline std::optional<int> ParseFlags(CLI::App& app, int argc, char** argv,
                                     const std::string& tool) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    return ReportFailure(tool, kExitBadInput, std::string(e.what()) + " (see --help)");
  }
  return std::nullopt;
}

}  // namespace ft::tools
