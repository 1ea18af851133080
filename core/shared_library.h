#pragma once
// Parts of the programs that pull in heavy libraries (LibTorch, OpenCV's video writer) are built
// as shared libraries of their own and loaded only when a command needs them, so that every
// other command starts without loading and initialising those libraries. They live in one
// folder, found from the running executable in the same layout when built and installed:
// <exe dir>/../<libdir>/futuretracks (<build>/bin, <build>/tests and <build>/perf next to
// <build>/<libdir>; <prefix>/bin next to <prefix>/<libdir>). A library is loaded once per
// process and never unloaded.
//
// Such a library exports its entry and ft_library_version(), which returns the ft::kVersion it
// was built with; a library of another version is refused:
//   FT_LIBRARY_EXPORT const char* ft_library_version() { return ft::kVersion; }
//   FT_LIBRARY_EXPORT const MyApi* my_entry() { return &kApi; }
#include <filesystem>
#include <string>

#define FT_LIBRARY_EXPORT extern "C" __attribute__((visibility("default")))

namespace ft {

// <exe dir>/../<libdir>/futuretracks/<file>
std::filesystem::path ProgramLibraryPath(const std::string& file);

// Loads ProgramLibraryPath(file) (a library already loaded is not loaded again) and returns the
// address of its exported symbol `entry`. `what` names the library in errors ("the LibTorch
// methods"). Throws ft::IoError (exit 2) naming the library's path and the loader's message
// (dlerror()) when it cannot be loaded or lacks the symbol, and naming both versions when it is of
// another version.
void* LoadProgramLibrary(const std::string& file, const char* entry, const std::string& what);

// The table of functions returned by the library's entry `const Api* entry()`.
template <typename Api>
const Api& LoadProgramLibraryApi(const std::string& file, const char* entry,
                                 const std::string& what) {
  return *reinterpret_cast<const Api* (*)()>(LoadProgramLibrary(file, entry, what))();
}

}  // namespace ft
