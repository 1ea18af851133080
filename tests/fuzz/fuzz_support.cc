#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <system_error>

#include "tests/fuzz/fuzz_target.h"

namespace ft::fuzz {
namespace fs = std::filesystem;

std::map<std::string, FuzzFunction>& FuzzTargets() {
  static std::map<std::string, FuzzFunction> targets;
  return targets;
}

bool RegisterFuzzTarget(const char* name, FuzzFunction function) {
  FuzzTargets()[name] = function;
  return true;
}

namespace {
void RemoveScratchDir() {
  std::error_code ec;
  fs::remove_all(ScratchDir(), ec);
}
}  // namespace

const fs::path& ScratchDir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("ft-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::atexit(RemoveScratchDir);
    return d;
  }();
  return dir;
}

fs::path WriteScratchFile(const fs::path& relative, std::string_view bytes) {
  const fs::path path = ScratchDir() / relative;
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) std::abort();  // the scratch folder must be writable
  return path;
}

}  // namespace ft::fuzz
