#include "core/shard.h"

#include <cstdio>

#include "core/error.h"

namespace ft {

Shard ParseShard(const std::string& text, const std::string& flag) {
  int i = 0, n = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &tail) != 2) {
    throw InputError(flag + ": expected i/N (e.g. 0/4), got '" + text + "'");
  }
  if (n < 1 || i < 0 || i >= n) {
    throw InputError(flag + ": expected 0 <= i < N in i/N, got '" + text + "'");
  }
  return {i, n};
}

}  // namespace ft
