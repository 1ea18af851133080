#pragma once
// The benchmark's prediction cache: a method's K samples for one scene, kept in the report
// folder so that a re-run with the same arguments reuses every finished result and an
// interrupted run loses at most the scenes in flight.
//
//   REPORT_DIR/cache/<split>/<scene>/<method slug>.npy   float32 [K, T, Gy, Gx, 2] samples
//   REPORT_DIR/cache/<split>/<scene>/<method slug>.json  {"key": <key>, "seconds": <time>}
//
// The key holds everything the samples depend on: the cache format, the method spec, K, the
// benchmark seed, the split and scene, the scene's seed and manifest checksums, T and the
// grid, then the method's own fields (ResolvedMethod::cache_key_fields). A result is reused
// only when its stored key equals the new one exactly.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "benchmarks/methods/forecast_method.h"
#include "core/json_io.h"
#include "core/npy.h"

namespace ft::benchmarks {

// The cache's format; a key of another format never hits.
inline constexpr int kCacheFormat = 1;

// The key of one (method, scene). `input` gives the split, scene, K, T and grid;
// `benchmark_seed` is the run's --seed, `scene_seed` the scene's own seed, `fingerprint` the
// scene's manifest checksums; `method_fields` are appended in their order.
OrderedJson CacheKey(const std::string& method_spec, std::uint64_t benchmark_seed,
                     const ForecastInput& input, std::uint64_t scene_seed,
                     const std::string& fingerprint, const OrderedJson& method_fields);

// {"size", "mtime_ns"} of a file, for the keys of inputs that live outside the data; null
// when the file cannot be inspected (the key then changes once it can).
OrderedJson FileStamp(const std::filesystem::path& path);

// Reads cached samples back: ft::InputError naming the file unless it holds float32 `shape`.
NpyArray ReadCachedSamples(const std::filesystem::path& npy,
                           const std::vector<std::int64_t>& shape);

// One (method, scene) slot of the cache.
class CacheEntry {
 public:
  // The slot of method `slug` for scene `scene_id` of `split` under report folder `out`,
  // holding samples of `shape` ([K, T, Gy, Gx, 2]) made under `key`.
  CacheEntry(const std::filesystem::path& out, const std::string& split,
             const std::string& scene_id, const std::string& slug, OrderedJson key,
             std::vector<std::int64_t> shape);

  const std::filesystem::path& samples_path() const { return npy_; }
  const OrderedJson& key() const { return key_; }

  // Whether a finished result with exactly this key is on disk; its prediction time (as
  // recorded when it was made) in *seconds. An unreadable or foreign entry is a miss.
  bool Hit(double* seconds) const;
  // Stores samples made in `seconds`: the samples, then the key, each written atomically,
  // so an entry whose key is on disk is complete. Throws ft::IoError.
  void Write(const std::vector<float>& samples, double seconds) const;
  // The stored samples (ReadCachedSamples).
  NpyArray Read() const { return ReadCachedSamples(npy_, shape_); }

 private:
  std::filesystem::path npy_;   // the samples
  std::filesystem::path meta_;  // their key and timing
  OrderedJson key_;
  std::vector<std::int64_t> shape_;
};

}  // namespace ft::benchmarks
