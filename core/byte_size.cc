#include "core/byte_size.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "core/error.h"

namespace ft {

std::int64_t ParseByteSize(const std::string& text, const std::string& flag) {
  const auto refuse = [&] {
    throw InputError(flag +
                     ": expected a size such as 8G, 512MiB or 2000000000 (units k, M, "
                     "G, T of 1000 and Ki, Mi, Gi, Ti of 1024, optionally followed by B), got '" +
                     text + "'");
  };
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(value) || value < 0) refuse();
  std::string unit(end);
  if (!unit.empty() && unit.back() == 'B') unit.pop_back();
  const bool binary = !unit.empty() && unit.back() == 'i';
  if (binary) unit.pop_back();
  double scale = 1;
  if (unit.size() > 1) refuse();
  if (!unit.empty()) {
    const std::string units = "kMGT";
    const char c = unit[0] == 'K' || unit[0] == 'k'
                       ? 'k'
                       : static_cast<char>(std::toupper(static_cast<unsigned char>(unit[0])));
    const std::size_t power = units.find(c);
    if (power == std::string::npos) refuse();
    scale = std::pow(binary ? 1024.0 : 1000.0, static_cast<double>(power + 1));
  } else if (binary) {
    refuse();
  }
  const double bytes = value * scale;
  if (bytes >= static_cast<double>(std::numeric_limits<std::int64_t>::max())) refuse();
  return static_cast<std::int64_t>(bytes);
}

std::string FormatBytes(std::int64_t bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB"};
  double value = static_cast<double>(bytes);
  int u = 0;
  while (value >= 1000 && u < 5) {
    value /= 1000;
    ++u;
  }
  char buf[32];
  if (u == 0) {
    std::snprintf(buf, sizeof buf, "%lld B", static_cast<long long>(bytes));
  } else {
    std::snprintf(buf, sizeof buf, value < 100 ? "%.1f %s" : "%.0f %s", value, units[u]);
  }
  return buf;
}

}  // namespace ft
