#include "core/shared_library.h"

#include <dlfcn.h>

#include "core/data_dir.h"
#include "core/error.h"
#include "core/version.h"

#ifndef FT_PROGRAM_LIBRARY_RELDIR
#error "FT_PROGRAM_LIBRARY_RELDIR (the libraries' folder relative to bin/) is not set"
#endif

namespace ft {
namespace fs = std::filesystem;

fs::path ProgramLibraryPath(const std::string& file) {
  return (ExecutableDir() / FT_PROGRAM_LIBRARY_RELDIR / file).lexically_normal();
}

void* LoadProgramLibrary(const std::string& file, const char* entry, const std::string& what) {
  const fs::path path = ProgramLibraryPath(file);
  const std::string where = "cannot load " + what + " ('" + path.string() + "'): ";
  // RTLD_NOW: a library that cannot be fully linked fails here, not at a later call
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    throw IoError(where + dlerror() + " (build all targets, or install with cmake --install)");
  }
  using VersionFn = const char* (*)();
  const auto version = reinterpret_cast<VersionFn>(dlsym(handle, "ft_library_version"));
  if (version == nullptr) throw IoError(where + dlerror());
  if (std::string(version()) != kVersion) {
    throw IoError(where + "it is from futuretracks " + version() + ", this program is " + kVersion);
  }
  void* symbol = dlsym(handle, entry);
  if (symbol == nullptr) throw IoError(where + dlerror());
  return symbol;
}

}  // namespace ft
