#pragma once
// Where the files futuretracks ships with its programs live (the LibTorch methods' checkpoints,
// the training recipe): <prefix>/share/futuretracks, found from the running executable's
// folder (<prefix>/bin, or <build>/bin, <build>/tests, <build>/perf in a build tree), so
// installed and built programs alike run from any working directory. No source path is
// compiled in.
#include <filesystem>

namespace ft {

// The folder of the running executable (/proc/self/exe's parent).
std::filesystem::path ExecutableDir();

// <exe dir>/../share/futuretracks, or the FT_DATA_DIR environment variable when it is set.
// Throws ft::IoError naming the folders tried when none exists.
std::filesystem::path SharedDataDir();

}  // namespace ft
