#include "core/rng.h"

#include <cmath>

#include "core/error.h"

namespace ft {
namespace {
constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;
}

std::uint64_t Mix64(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t HashString(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return Mix64(h);
}

std::uint64_t DeriveSeed(std::uint64_t parent, std::uint64_t counter) {
  return Mix64(parent ^ Mix64(counter + kGolden));
}

std::uint64_t SceneSeed(std::uint64_t dataset_seed, std::string_view split,
                        std::uint64_t scene_index) {
  return DeriveSeed(DeriveSeed(dataset_seed, HashString(split)), scene_index);
}

std::uint64_t FutureSeed(std::uint64_t scene_seed, std::uint64_t future_index,
                         std::uint64_t attempt) {
  // a distinct first counter keeps future seeds apart from any other stream of the scene
  return DeriveSeed(
      DeriveSeed(DeriveSeed(scene_seed, 0x66757475726573ULL /* "futures" */), future_index),
      attempt);
}

std::uint64_t Rng::NextU64() {
  state_ += kGolden;
  return Mix64(state_);
}

double Rng::Uniform() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

std::int64_t Rng::UniformInt(std::int64_t lo, std::int64_t hi) {
  FT_CHECK(lo <= hi);
  const std::uint64_t range = static_cast<std::uint64_t>(hi - lo) + 1;
  if (range == 0) return static_cast<std::int64_t>(NextU64());  // full 64-bit range
  // rejection sampling: discard the incomplete top bucket
  const std::uint64_t limit = (~std::uint64_t{0} / range) * range;
  std::uint64_t v;
  do {
    v = NextU64();
  } while (v >= limit);
  return lo + static_cast<std::int64_t>(v % range);
}

double Rng::Normal() {
  double u1 = Uniform();
  while (u1 <= 0.0) u1 = Uniform();
  const double u2 = Uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace ft
