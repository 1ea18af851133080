#pragma once
// The fuzz harnesses of the readers of outside input. Each harness file defines its entry with
// FT_FUZZ_TARGET(name) { ... data, size ... }: built with libFuzzer (FT_FUZZ_LIBFUZZER, the
// FT_FUZZ=ON build) that is the program's LLVMFuzzerTestOneInput; in every other build the body
// is registered under `name`, so fuzz_regression_test runs the seed corpus and every saved
// crash input through the same code.
//
// A body feeds the bytes to a reader inside ExpectRefusal(): an ft::InputError or ft::IoError
// is the reader refusing bad input, as it should; any other exception, a crash, a leak,
// undefined behaviour, more than 1 s or more than 256 MB is a finding.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include "core/error.h"

namespace ft::fuzz {

using FuzzFunction = void (*)(const std::uint8_t* data, std::size_t size);

// The harnesses linked into this program, by name.
std::map<std::string, FuzzFunction>& FuzzTargets();
bool RegisterFuzzTarget(const char* name, FuzzFunction function);

// Runs `read`; swallows the refusals a reader may answer bad input with.
template <class Read>
void ExpectRefusal(Read&& read) {
  try {
    read();
  } catch (const ft::InputError&) {
  } catch (const ft::IoError&) {
  }
}

// A folder of this process's own under the system's temporary folder (removed at exit), for
// readers that take a path: WriteScratchFile() writes `bytes` to `relative` inside it (parent
// folders created) and returns the full path.
const std::filesystem::path& ScratchDir();
std::filesystem::path WriteScratchFile(const std::filesystem::path& relative,
                                       std::string_view bytes);

inline std::string_view AsText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace ft::fuzz

#ifdef FT_FUZZ_LIBFUZZER
#define FT_FUZZ_TARGET(name)                                                          \
  static void FtFuzzBody_##name(const std::uint8_t* data, std::size_t size);          \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    FtFuzzBody_##name(data, size);                                                    \
    return 0;                                                                         \
  }                                                                                   \
  static void FtFuzzBody_##name(const std::uint8_t* data, std::size_t size)
#else
#define FT_FUZZ_TARGET(name)                                                 \
  static void FtFuzzBody_##name(const std::uint8_t* data, std::size_t size); \
  [[maybe_unused]] static const bool ft_fuzz_registered_##name =             \
      ::ft::fuzz::RegisterFuzzTarget(#name, FtFuzzBody_##name);              \
  static void FtFuzzBody_##name(const std::uint8_t* data, std::size_t size)
#endif
