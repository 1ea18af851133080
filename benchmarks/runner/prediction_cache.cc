#include "benchmarks/runner/prediction_cache.h"

#include <chrono>
#include <exception>

#include "core/error.h"

namespace ft::benchmarks {
namespace fs = std::filesystem;

OrderedJson CacheKey(const std::string& method_spec, std::uint64_t benchmark_seed,
                     const ForecastInput& input, std::uint64_t scene_seed,
                     const std::string& fingerprint, const OrderedJson& method_fields) {
  OrderedJson key = {{"format", kCacheFormat},   {"method", method_spec},
                     {"samples", input.samples}, {"seed", benchmark_seed},
                     {"split", input.split},     {"scene", input.scene_id},
                     {"scene_seed", scene_seed}, {"fingerprint", fingerprint},
                     {"frames", input.frames},   {"grid", {input.grid_y, input.grid_x}}};
  for (const auto& [name, value] : method_fields.items()) key[name] = value;
  return key;
}

OrderedJson FileStamp(const fs::path& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) return nullptr;
  const auto mtime = fs::last_write_time(path, ec);
  if (ec) return nullptr;
  return {{"size", size},
          {"mtime_ns",
           std::chrono::duration_cast<std::chrono::nanoseconds>(mtime.time_since_epoch()).count()}};
}

NpyArray ReadCachedSamples(const fs::path& npy, const std::vector<std::int64_t>& shape) {
  NpyArray a = ReadNpy(npy);
  if (a.dtype != DType::kFloat32 || a.shape != shape) {
    throw InputError("cache file '" + npy.string() + "' holds " + DTypeName(a.dtype) + " " +
                     ShapeToString(a.shape) + ", expected float32 " + ShapeToString(shape) +
                     "; delete it to recompute");
  }
  return a;
}

CacheEntry::CacheEntry(const fs::path& out, const std::string& split, const std::string& scene_id,
                       const std::string& slug, OrderedJson key, std::vector<std::int64_t> shape)
    : key_(std::move(key)), shape_(std::move(shape)) {
  const fs::path dir = out / "cache" / split / scene_id;
  npy_ = dir / (slug + ".npy");
  meta_ = dir / (slug + ".json");
}

bool CacheEntry::Hit(double* seconds) const {
  std::error_code ec;
  if (!fs::is_regular_file(meta_, ec) || !fs::is_regular_file(npy_, ec)) return false;
  std::int64_t floats = 1;
  for (std::int64_t d : shape_) floats *= d;
  const auto size = fs::file_size(npy_, ec);
  if (ec || size < static_cast<std::uintmax_t>(floats) * sizeof(float)) return false;
  try {
    const Json meta = ReadJsonFile(meta_);
    if (Json(key_) != meta.at("key")) return false;
    *seconds = meta.value("seconds", 0.0);
  } catch (const std::exception&) {
    return false;  // unreadable or foreign: recompute
  }
  return true;
}

void CacheEntry::Write(const std::vector<float>& samples, double seconds) const {
  std::error_code ec;
  fs::create_directories(npy_.parent_path(), ec);
  if (ec) {
    throw IoError("cannot create the cache folder '" + npy_.parent_path().string() +
                  "': " + ec.message());
  }
  WriteNpy(npy_, DType::kFloat32, shape_, samples.data());
  const OrderedJson meta = {{"key", key_}, {"seconds", seconds}};
  WriteJsonFile(meta_, meta);
}

}  // namespace ft::benchmarks
