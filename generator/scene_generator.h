#pragma once
// Generation of one scene directory: sample the scene, roll out its futures, (render,) and
// write every file into a staging directory that is renamed into place only when complete.
// A scene's futures are independent given the scene (counter-based seeds), so the workers of
// a run may share a scene future by future.
#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/checksum.h"
#include "core/json_io.h"
#include "dataset/scene_entry.h"
#include "generator/generate_config.h"
#include "scenes/preset.h"
#include "scenes/scene_spec.h"
#include "scenes/shape_pool.h"
#include "sim/engine.h"
#include "sim/future_rollout.h"
#include "sim/rollout_check.h"

namespace ft::render {
class RolloutRenderer;
struct DepthFlow;
struct RenderedRollout;
}  // namespace ft::render

namespace ft::generator {

// One scene as SceneWrite writes it, in memory: the arrays of the files (docs/format.md) and
// scene.json. record.sha256 is left empty.
struct SceneArrays {
  dataset::SceneEntry record;  // the scene's manifest entry
  OrderedJson scene_json;      // scene.json
  int futures = 0, frames = 0, objects = 0, grid = 0, width = 0, height = 0;
  std::vector<std::uint8_t> image;          // image.png: [H, W, 3]
  std::vector<std::uint8_t> mask;           // mask.png: [H, W]
  std::vector<std::uint8_t> query_objects;  // [G, G]
  std::vector<float> poses;                 // [F, T, N, 7]
  std::vector<float> tracks;                // [F, T, G, G, 2]
  std::vector<std::uint8_t> visible;        // [F, T, G, G]
};

// Receives each future as it is made (its frames are not kept): the future index, its rollout
// (trajectory, collision events when config.outputs asks for them), then its renders
// (frames[t].rgb for the frames config.frames keeps, frames[t].ids for all).
using FutureFramesSink =
    std::function<void(int, const sim::FutureRollout&, const render::RenderedRollout&)>;

// A scene whose futures are being made: the sampled initial state shared by every future and
// the arrays, sized for all futures, of which each future fills its own slots. The futures of
// one scene may be made by different workers, in any order and at the same time (each by one
// worker): the bytes do not depend on which worker made which future.
class SceneInProgress {
 public:
  // Samples scene `index` of config.split. Throws what scene sampling throws.
  SceneInProgress(const GenerateConfig& config, const scenes::PresetConfig& preset,
                  const std::vector<scenes::ShapeOption>& pool, int index);
  int futures() const { return arrays_.futures; }
  // Assembles what the futures made (the scene.json with its future records, the rejection
  // counts by fault name) once every future is made, and hands the arrays over.
  SceneArrays Finish();

 private:
  friend class SceneWorker;
  std::uint64_t serial_;  // unique in the process: which scene a worker's renderer holds
  scenes::SceneSpec scene_;
  SceneArrays arrays_;
  std::vector<OrderedJson> future_records_;
  std::vector<std::array<int, sim::kRolloutFaultCount>> rejections_;
};

// A scene being written to <out>/<split>/<id>/: its futures' files go into a staging directory
// as the futures are made, and Commit() writes the arrays and the scene description, checksums
// every file and renames the directory into place. Unless committed, the staging directory is
// removed with the object.
class SceneWrite {
 public:
  SceneWrite(const GenerateConfig& config, const scenes::PresetConfig& preset,
             const std::vector<scenes::ShapeOption>& pool, int index);
  ~SceneWrite();
  SceneWrite(const SceneWrite&) = delete;
  SceneWrite& operator=(const SceneWrite&) = delete;

  SceneInProgress& scene() { return scene_; }
  const std::filesystem::path& dir() const { return staging_; }
  // The checksums of the scene's files as they are written (its workers record into them).
  FileChecksums& checksums() { return checksums_; }
  // Counts one more future made; true for the call that counts the last one (thread-safe:
  // the futures' writes happen before it for the caller that gets true).
  bool FutureDone();
  // Once every future is made: writes the scene's own files and moves it into place; returns
  // the scene's manifest entry (dataset::MergeIntoManifest).
  dataset::SceneEntry Commit();

 private:
  const GenerateConfig& config_;
  std::filesystem::path staging_;
  SceneInProgress scene_;
  FileChecksums checksums_;
  std::atomic<int> remaining_;
  bool committed_ = false;
};

// Per-thread state: one engine and one renderer (with its own OSMesa context, current on
// the thread that created the worker) reused across scenes and futures. Create and use a
// worker on one thread only.
class SceneWorker {
 public:
  // Throws ft::InputError on an unknown engine and ft::Error if OSMesa cannot be used.
  SceneWorker(const GenerateConfig& config, const scenes::PresetConfig& preset,
              const std::vector<scenes::ShapeOption>& pool);
  ~SceneWorker();

  // Makes future `f` of `scene`: rolls it out, renders what config.frames and config.outputs
  // ask for, fills its slots of the scene's arrays and hands its frames to `sink` (may be
  // empty).
  void MakeFuture(SceneInProgress& scene, int f, const FutureFramesSink& sink);
  // Makes future `f` of `scene` and writes its per-future files (frame PNGs, --outputs) into
  // the scene's staging directory.
  void WriteFuture(SceneWrite& scene, int f);

  // Generates scene `index` in memory, handing each future's frames to `sink` (may be empty);
  // the bytes a SceneWrite writes. config.out is not used.
  SceneArrays Compute(int index, const FutureFramesSink& sink);

  const sim::Engine& engine() const { return *engine_; }
  // The OpenGL renderer string, for manifests.
  std::string renderer_info() const;

 private:
  const GenerateConfig& config_;
  const scenes::PresetConfig& preset_;
  const std::vector<scenes::ShapeOption>& pool_;
  std::unique_ptr<sim::Engine> engine_;
  std::unique_ptr<render::RolloutRenderer> renderer_;
  std::uint64_t renderer_scene_ = 0;  // serial of the scene the renderer was begun with
  std::unique_ptr<render::DepthFlow> depth_flow_;  // reused buffers of the optional outputs
  // a rollout's frames and tracks, reused by every future of every scene (its buffers are
  // written over, not allocated again)
  std::unique_ptr<render::RenderedRollout> rendered_;
};

}  // namespace ft::generator
