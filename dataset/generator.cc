#include "dataset/generator.h"

#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/progress.h"
#include "dataset/manifest.h"
#include "dataset/scene_generator.h"
#include "scenes/preset.h"
#include "scenes/shape_pool.h"
#include "sim/engine_registry.h"

namespace ft::dataset {
namespace fs = std::filesystem;

namespace {

void CreateOutputDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw IoError("generate-dataset: cannot create output directory '" + dir.string() +
                  "': " + (ec ? ec.message() : "not a directory"));
  }
  // probe that files can be created here before any work is done
  const fs::path probe = dir / ".write-probe";
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (f == nullptr) {
    throw IoError("generate-dataset: output directory '" + dir.string() + "' is not writable");
  }
  std::fclose(f);
  fs::remove(probe, ec);
}

}  // namespace

GenerateSummary GenerateDataset(const GenerateConfig& config) {
  const auto t0 = std::chrono::steady_clock::now();
  Validate(config);

  // resolve everything that can fail on bad input before touching the disk
  scenes::PresetConfig preset = scenes::PresetByName(config.preset);
  if (!config.config_file.empty()) scenes::ApplyConfigFile(config.config_file, &preset);
  ApplyToPreset(config, &preset);
  scenes::Validate(preset, "preset '" + config.preset + "'");
  const std::string engine_version = sim::MakeEngine(config.engine)->version();
  const std::vector<scenes::ShapeOption> shapes = scenes::BuildShapePool(preset);

  std::vector<int> indices;
  for (int i = config.start; i < config.start + config.scenes; ++i) {
    if (i % config.shard_count == config.shard_index) indices.push_back(i);
  }

  GenerateSummary summary;
  summary.split_dir = config.out / config.split;
  CreateOutputDirectory(summary.split_dir);

  // scenes are claimed from a shared counter; each result lands in its own slot
  std::vector<SceneRecord> records(indices.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mu;
  Progress progress("generate " + config.split, static_cast<std::int64_t>(indices.size()));
  // the calling thread's worker is made first, so a missing OSMesa fails before any work
  SceneWorker main_worker(config, preset, shapes);
  const std::string renderer_info = main_worker.renderer_info();
  auto work = [&](SceneWorker* given) {
    try {
      std::unique_ptr<SceneWorker> own;
      if (given == nullptr) own = std::make_unique<SceneWorker>(config, preset, shapes);
      SceneWorker& worker = given != nullptr ? *given : *own;
      while (!failed) {
        const std::size_t k = next++;
        if (k >= indices.size()) break;
        records[k] = worker.Generate(indices[k]);
        progress.Advance();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mu);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  const int threads = std::min<int>(config.threads, std::max<std::size_t>(1, indices.size()));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, nullptr);
  work(&main_worker);
  for (auto& th : pool) th.join();
  progress.Finish();
  if (error) std::rethrow_exception(error);

  // the manifest (one per shard when sharded; `merge` joins them)
  SplitIdentity identity{OutputDefiningJson(config), scenes::ToJson(preset),
                         {{"name", config.engine}, {"version", engine_version}},
                         {{"renderer", renderer_info}}};
  summary.manifest = config.shard_count == 1
                         ? config.out / "dataset.json"
                         : config.out / ("dataset.shard-" + std::to_string(config.shard_index) +
                                         "-of-" + std::to_string(config.shard_count) + ".json");
  std::vector<OrderedJson> entries;
  for (const auto& r : records) entries.push_back(SceneEntry(r));
  MergeIntoManifest(summary.manifest, config.split, identity, entries);
  summary.scenes_written = static_cast<int>(indices.size());
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace ft::dataset
