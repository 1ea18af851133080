// The prediction cache: the key's exact bytes (a cache made by an earlier build must still
// hit), hits and misses, the files it writes and the check on reading them back.
#include "benchmarks/runner/prediction_cache.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "tests/benchmarks/benchmark_test_data.h"

namespace ft::benchmarks {
namespace {

namespace fs = std::filesystem;
using testing::FreshTempDir;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

ForecastInput SceneInput() {
  ForecastInput in;
  in.split = "eval-id";
  in.scene_id = "00003";
  in.frames = 24;
  in.grid_y = in.grid_x = 16;
  in.samples = 8;
  in.seed = 99;  // the derived per-scene seed is not part of the key
  return in;
}

TEST(CacheKey, HasExactlyTheseBytes) {
  const OrderedJson key = CacheKey("oracle-resim:bullet", 7, SceneInput(), 1234567890123ull,
                                   "abc123", OrderedJson::object());
  EXPECT_EQ(key.dump(),
            R"({"format":1,"method":"oracle-resim:bullet","samples":8,"seed":7,"split":"eval-id",)"
            R"("scene":"00003","scene_seed":1234567890123,"fingerprint":"abc123","frames":24,)"
            R"("grid":[16,16]})");
}

TEST(CacheKey, AppendsTheMethodsFieldsInOrder) {
  const OrderedJson fields = {{"train_split", "train"}, {"file", nullptr}};
  const OrderedJson key = CacheKey("nearest-neighbour", 0, SceneInput(), 5, "", fields);
  EXPECT_EQ(key.dump(),
            R"({"format":1,"method":"nearest-neighbour","samples":8,"seed":0,"split":"eval-id",)"
            R"("scene":"00003","scene_seed":5,"fingerprint":"","frames":24,"grid":[16,16],)"
            R"("train_split":"train","file":null})");
}

TEST(FileStamp, IsSizeAndModificationTimeOrNull) {
  const fs::path dir = FreshTempDir("ft_cache_stamp");
  WriteFileAtomic(dir / "x.bin", std::string("12345"));
  const OrderedJson stamp = FileStamp(dir / "x.bin");
  EXPECT_EQ(stamp.at("size"), 5);
  EXPECT_TRUE(stamp.at("mtime_ns").is_number_integer());
  EXPECT_TRUE(FileStamp(dir / "missing.bin").is_null());
  fs::remove_all(dir);
}

TEST(CacheEntry, LivesUnderCacheSplitSceneAndSlug) {
  const CacheEntry e("/r", "eval-id", "00003", "oracle-resim_bullet", OrderedJson::object(),
                     {1, 2, 4, 4, 2});
  EXPECT_EQ(e.samples_path(), fs::path("/r/cache/eval-id/00003/oracle-resim_bullet.npy"));
}

TEST(CacheEntry, HitsOnlyWithTheSameKeyOnceWritten) {
  const fs::path dir = FreshTempDir("ft_cache_entry");
  const std::vector<std::int64_t> shape = {2, 16, 4, 4, 2};
  const std::vector<float> samples(2 * 16 * 4 * 4 * 2, 1.5f);
  const OrderedJson key = CacheKey("static", 0, SceneInput(), 1, "f", OrderedJson::object());
  const CacheEntry entry(dir, "eval-id", "00003", "static", key, shape);
  double seconds = -1.0;
  EXPECT_FALSE(entry.Hit(&seconds));
  EXPECT_EQ(seconds, -1.0);

  entry.Write(samples, 0.25);
  EXPECT_TRUE(entry.Hit(&seconds));
  EXPECT_EQ(seconds, 0.25);
  const Json meta = ReadJsonFile(dir / "cache/eval-id/00003/static.json");
  EXPECT_EQ(meta.at("key"), Json(key));
  const NpyArray back = entry.Read();
  EXPECT_EQ(back.shape, shape);
  EXPECT_EQ(back.Data<float>()[7], 1.5f);

  // another key (here: another benchmark seed) misses the same slot
  const OrderedJson other = CacheKey("static", 1, SceneInput(), 1, "f", OrderedJson::object());
  EXPECT_FALSE(CacheEntry(dir, "eval-id", "00003", "static", other, shape).Hit(&seconds));
  // a foreign meta file is a miss, not an error
  WriteFileAtomic(dir / "cache/eval-id/00003/static.json", std::string("not json"));
  EXPECT_FALSE(entry.Hit(&seconds));
  fs::remove_all(dir);
}

TEST(ReadCachedSamples, NamesTheFileOfAnotherShape) {
  const fs::path dir = FreshTempDir("ft_cache_shape");
  const fs::path npy = dir / "s.npy";
  WriteNpy(npy, {1, 16, 4, 4, 2}, std::vector<float>(16 * 4 * 4 * 2, 0.0f));
  EXPECT_THAT(
      [&] {
        ReadCachedSamples(npy, {2, 16, 4, 4, 2});
      },
      ThrowsMessage<InputError>(HasSubstr("'" + npy.string() +
                                          "' holds float32 [1, 16, 4, 4, 2], expected "
                                          "float32 [2, 16, 4, 4, 2]; delete it to recompute")));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ft::benchmarks
