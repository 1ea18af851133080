#include "generator/generator.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "core/error.h"
#include "core/parallel_for.h"
#include "core/progress.h"
#include "core/writer_lock.h"
#include "dataset/layout.h"
#include "dataset/manifest.h"
#include "generator/resume.h"
#include "generator/run_size.h"
#include "generator/scene_generator.h"
#include "scenes/preset.h"
#include "scenes/shape_pool.h"
#include "sim/engine_registry.h"

namespace ft::generator {
namespace fs = std::filesystem;

namespace {

void CreateOutputDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw IoError("cannot create output directory '" + dir.string() +
                  "': " + (ec ? ec.message() : "not a directory"));
  }
  // probe that files can be created here before any work is done
  const fs::path probe = dir / ".write-probe";
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (f == nullptr) {
    throw IoError("output directory '" + dir.string() +
                  "' is not writable: " + std::strerror(errno));
  }
  std::fclose(f);
  fs::remove(probe, ec);
}

// Generates the scenes todo[j] (indices[todo[j]]) on config.threads workers, each entry into
// entries[todo[j]] and recorded by `resume` as it is committed; returns the renderer's
// description.
std::string GenerateScenes(const GenerateConfig& config, const scenes::PresetConfig& preset,
                           const std::vector<scenes::ShapeOption>& shapes,
                           const std::vector<int>& indices, const std::vector<std::size_t>& todo,
                           const ResumeState& resume, std::vector<dataset::SceneEntry>& entries) {
  // one SceneWorker (engine, renderer, OSMesa context) per worker thread, each made before any
  // scene is generated, so a missing OSMesa fails before any work. The work is handed out
  // future by future, scene after scene, so that the workers stay busy to the end of a run
  // with few scenes; a scene is sampled by the first worker to take one of its futures, and
  // written by the worker that finishes its last one: its entry lands in its slot, and its
  // record beside the scene once the scene is in place
  struct Slot {
    std::once_flag sampled;
    std::unique_ptr<SceneWrite> scene;
  };
  std::vector<Slot> slots(todo.size());
  const int futures = config.futures;
  std::string renderer_info;
  Progress progress("generate " + config.split, static_cast<std::int64_t>(todo.size()) * futures);
  ParallelForEach(
      static_cast<std::int64_t>(todo.size()) * futures, ParallelOptions{config.threads, true},
      [&](int w) {
        auto worker = std::make_unique<SceneWorker>(config, preset, shapes);
        if (w == 0) renderer_info = worker->renderer_info();
        return worker;
      },
      [&](std::unique_ptr<SceneWorker>& worker, std::int64_t i) {
        Slot& slot = slots[i / futures];
        const std::size_t k = todo[i / futures];
        std::call_once(slot.sampled, [&] {
          slot.scene = std::make_unique<SceneWrite>(config, preset, shapes, indices[k]);
        });
        worker->WriteFuture(*slot.scene, static_cast<int>(i % futures));
        progress.Advance();
        if (slot.scene->FutureDone()) {
          entries[k] = slot.scene->Commit();
          slot.scene.reset();
          resume.RecordScene(entries[k]);
        }
      });
  progress.Finish();
  return renderer_info;
}

}  // namespace

GenerateSummary GenerateDataset(const GenerateConfig& config) {
  const auto t0 = std::chrono::steady_clock::now();
  Validate(config);

  // resolve everything that can fail on bad input before touching the disk
  const scenes::PresetConfig preset = ResolvePreset(config);
  const std::string engine_version = sim::MakeEngine(config.engine)->version();
  const std::vector<scenes::ShapeOption> shapes = scenes::BuildShapePool(preset);

  std::vector<int> indices;
  for (int i = config.start; i < config.start + config.scenes; ++i) {
    if (i % config.shard_count == config.shard_index) indices.push_back(i);
  }

  // one writer per part of the root (core/writer_lock.h), from before the first read of what
  // is there to the manifest
  const WriterLock lock(config.out, Shard{config.shard_index, config.shard_count});

  // a split is extended only with the identity it was made with: checked before any scene is
  // written, so a refused run leaves the dataset as it was
  GenerateSummary summary;
  summary.manifest =
      config.shard_count == 1
          ? dataset::ManifestPath(config.out)
          : dataset::ShardManifestPath(config.out, config.shard_index, config.shard_count);
  dataset::SplitIdentity identity{OutputDefiningJson(config),
                                  scenes::ToJson(preset),
                                  {{"name", config.engine}, {"version", engine_version}},
                                  OrderedJson::object()};
  dataset::CheckSplitIdentity(summary.manifest, config.split, identity);
  summary.split_dir = dataset::SplitDir(config.out, config.split);
  // a run that fails leaves no empty split folder behind (the lock, none of the root it made)
  struct RemoveIfEmpty {
    fs::path dir;
    bool armed;
    ~RemoveIfEmpty() {
      std::error_code ec;
      if (armed) fs::remove(dir, ec);  // only an empty folder is removed
    }
  } split_made{summary.split_dir, !fs::exists(summary.split_dir)};
  CreateOutputDirectory(summary.split_dir);

  // what an earlier run of the same command left complete is kept (generator/resume.h)
  const ResumeState resume(config.out, config.split, summary.manifest, identity);
  std::vector<dataset::SceneEntry> entries(indices.size());
  std::vector<std::size_t> todo;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (std::optional<dataset::SceneEntry> kept = resume.CompletedScene(indices[k])) {
      entries[k] = std::move(*kept);
    } else {
      todo.push_back(k);
    }
  }

  std::string renderer_info =
      GenerateScenes(config, preset, shapes, indices, todo, resume, entries);
  if (todo.empty()) renderer_info = SceneWorker(config, preset, shapes).renderer_info();

  // the manifest (one per shard when sharded; `merge` joins them), then the records go
  identity.render = {{"renderer", renderer_info}};
  dataset::MergeIntoManifest(summary.manifest, config.split, identity, entries);
  resume.RemoveRecords(config.start, config.start + config.scenes);
  split_made.armed = false;
  summary.scenes_written = static_cast<int>(todo.size());
  summary.scenes_kept = static_cast<int>(indices.size() - todo.size());
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace ft::generator
