#pragma once
// What the machine gives a process: the memory it may use and the free space of a file system,
// for the checks a tool makes before it starts work that would not fit.
#include <cstdint>
#include <filesystem>
#include <string>

namespace ft {

struct MemoryLimit {
  std::int64_t bytes = 0;
  std::string source;  // "this machine's memory", "the cgroup's memory.max", "ulimit -v"
};

// The least of the machine's physical memory, the process's cgroup limit (cgroup v2
// memory.max) and its address-space limit (RLIMIT_AS, `ulimit -v`).
MemoryLimit ProcessMemoryLimit();

// The bytes an unprivileged writer may still write on the file system of `path`, or of its
// nearest existing parent when `path` does not exist yet; -1 when it cannot be told.
std::int64_t FreeDiskBytes(const std::filesystem::path& path);

}  // namespace ft
