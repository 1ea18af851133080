#include "core/system_resources.h"

#include <sys/resource.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <fstream>

namespace ft {
namespace fs = std::filesystem;

namespace {

// cgroup v2: the memory.max of the process's own cgroup ("max": none), 0 when there is none.
std::int64_t CgroupMemoryMax() {
  std::ifstream self("/proc/self/cgroup");
  std::string line, group;
  while (std::getline(self, line)) {
    if (line.rfind("0::", 0) == 0) group = line.substr(3);
  }
  if (group.empty()) return 0;
  std::ifstream max_file("/sys/fs/cgroup" + group + "/memory.max");
  std::string value;
  if (!(max_file >> value) || value == "max") return 0;
  try {
    return std::stoll(value);
  } catch (const std::exception&) {
    return 0;
  }
}

}  // namespace

MemoryLimit ProcessMemoryLimit() {
  MemoryLimit limit{static_cast<std::int64_t>(::sysconf(_SC_PHYS_PAGES)) * ::sysconf(_SC_PAGESIZE),
                    "this machine's memory"};
  if (const std::int64_t cgroup = CgroupMemoryMax(); cgroup > 0 && cgroup < limit.bytes) {
    limit = {cgroup, "its cgroup's memory.max"};
  }
  struct rlimit as {};
  if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY &&
      static_cast<std::int64_t>(as.rlim_cur) < limit.bytes) {
    limit = {static_cast<std::int64_t>(as.rlim_cur), "its address-space limit (ulimit -v)"};
  }
  return limit;
}

std::int64_t FreeDiskBytes(const fs::path& path) {
  fs::path p = fs::absolute(path);
  std::error_code ec;
  while (!fs::exists(p, ec) && p.has_parent_path() && p != p.parent_path()) p = p.parent_path();
  struct statvfs s {};
  if (::statvfs(p.c_str(), &s) != 0) return -1;
  return static_cast<std::int64_t>(s.f_bavail) * static_cast<std::int64_t>(s.f_frsize);
}

}  // namespace ft
