#pragma once
// Counter-based seeding and a small, portable random generator.
//
// Every random decision in futuretracks derives from a seed computed by hashing a path of
// counters: (dataset seed, split name, scene index) for a scene, (scene seed, future index,
// attempt) for a future. Any scene or future can therefore be regenerated on its own, in any
// order, on any thread or shard, with identical results.
//
// The generator is SplitMix64 (Steele, Lea & Flood 2014), and the distributions are written
// here rather than taken from <random>, whose distributions differ between standard libraries.
#include <cstdint>
#include <string_view>

namespace ft {

// SplitMix64 finaliser: a bijective 64-bit mix.
std::uint64_t Mix64(std::uint64_t x);

// Hash of a byte string (FNV-1a 64, then Mix64), used to fold split names into seeds.
std::uint64_t HashString(std::string_view s);

// Combines a parent seed with one counter: Mix64(parent ^ Mix64(counter + golden)).
std::uint64_t DeriveSeed(std::uint64_t parent, std::uint64_t counter);

// Seed of scene `scene_index` of `split` in a dataset with seed `dataset_seed`.
std::uint64_t SceneSeed(std::uint64_t dataset_seed, std::string_view split,
                        std::uint64_t scene_index);

// Seed of future `future_index` of a scene, for its `attempt`-th try (attempt > 0 after a
// rejected rollout).
std::uint64_t FutureSeed(std::uint64_t scene_seed, std::uint64_t future_index,
                         std::uint64_t attempt = 0);

// A deterministic generator. Cheap to copy; not thread-safe (use one per task).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}

  // Next raw 64-bit value.
  std::uint64_t NextU64();
  // Uniform on [0, 1) with 53 random bits.
  double Uniform();
  // Uniform on [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Uniform integer in [lo, hi] (inclusive), without modulo bias.
  std::int64_t UniformInt(std::int64_t lo, std::int64_t hi);
  // Standard normal (Box-Muller, using two uniforms per call).
  double Normal();

 private:
  std::uint64_t state_;
};

}  // namespace ft
