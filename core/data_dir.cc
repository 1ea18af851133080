#include "core/data_dir.h"

#include <cstdlib>

#include "core/error.h"

namespace ft {
namespace fs = std::filesystem;

fs::path ExecutableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw IoError("ft::ExecutableDir(): cannot read /proc/self/exe: " + ec.message());
  return exe.parent_path();
}

fs::path SharedDataDir() {
  if (const char* env = std::getenv("FT_DATA_DIR"); env != nullptr && *env != '\0') {
    if (!fs::is_directory(env)) {
      throw IoError(std::string("ft::SharedDataDir(): FT_DATA_DIR='") + env + "' is not a folder");
    }
    return env;
  }
  const fs::path dir = (ExecutableDir() / ".." / "share" / "futuretracks").lexically_normal();
  if (!fs::is_directory(dir)) {
    throw IoError("ft::SharedDataDir(): '" + dir.string() +
                  "' not found (install with cmake --install, or set FT_DATA_DIR)");
  }
  return dir;
}

}  // namespace ft
