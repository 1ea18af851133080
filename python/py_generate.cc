// futuretracks.generate_scene(): one scene of generate-dataset in memory. Each calling thread
// keeps one generator::SceneWorker (physics engine, renderer and its OSMesa context) and
// reuses it while the preset, engine, resolution, grid and frames per future stay the same;
// the GIL is released while the scene is made.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "generator/generate_config.h"
#include "generator/scene_generator.h"
#include "python/bindings.h"
#include "python/py_arrays.h"
#include "render/rollout_renderer.h"
#include "scenes/preset.h"
#include "scenes/shape_pool.h"

namespace ft::python {
namespace {

// A thread's worker and what it was made for. SceneWorker keeps references to `config`,
// `preset` and `pool`; the fields of `config` it reads per scene (seed, split, futures,
// frames) are set before each scene.
struct ThreadWorker {
  std::string key;  // preset, engine, resolution, grid, frames per future
  generator::GenerateConfig config;
  scenes::PresetConfig preset;
  std::vector<scenes::ShapeOption> pool;
  std::unique_ptr<generator::SceneWorker> worker;
};

thread_local std::unique_ptr<ThreadWorker> t_worker;

// The worker for `config` on this thread, made (or remade) when its key changed.
ThreadWorker& WorkerFor(const generator::GenerateConfig& config) {
  const std::string key = config.preset + "|" + config.engine + "|" +
                          std::to_string(*config.resolution) + "|" + std::to_string(config.grid) +
                          "|" + std::to_string(*config.frames_per_future);
  if (!t_worker || t_worker->key != key) {
    t_worker.reset();  // its OSMesa context goes before the next is made
    auto w = std::make_unique<ThreadWorker>();
    w->key = key;
    w->config = config;
    w->preset = scenes::PresetByName(config.preset);
    generator::ApplyToPreset(config, &w->preset);
    scenes::Validate(w->preset, "preset '" + config.preset + "'");
    w->pool = scenes::BuildShapePool(w->preset);
    w->worker = std::make_unique<generator::SceneWorker>(w->config, w->preset, w->pool);
    t_worker = std::move(w);
  }
  t_worker->config = config;
  return *t_worker;
}

py::dict GenerateScene(std::uint64_t seed, int scene_index, const std::string& split,
                       const std::string& preset, int futures, const std::string& engine,
                       const std::string& frames, int resolution, int grid, int frames_per_future) {
  generator::GenerateConfig config;
  config.out = "<memory>";  // not written
  config.split = split;
  config.preset = preset;
  config.start = scene_index;
  config.futures = futures;
  config.engine = engine;
  config.seed = seed;
  config.frames = dataset::FramesKeptFromName(frames);
  config.resolution = resolution;
  config.frames_per_future = frames_per_future;
  config.grid = grid;
  const bool all = config.frames == dataset::FramesKept::kAll;

  std::optional<generator::SceneArrays> s;
  std::vector<std::uint8_t> rgb, ids;  // [F, T, H, W, 3], [F, T, H, W] with frames "all"
  {
    py::gil_scoped_release release;
    if (scene_index < 0 || scene_index > 99999) {
      throw InputError("scene_index: expected an index in 0..99999, got " +
                       std::to_string(scene_index));
    }
    generator::Validate(config);
    ThreadWorker& w = WorkerFor(config);
    s = w.worker->Compute(scene_index,
                          [&](int, const sim::FutureRollout&, const render::RenderedRollout& r) {
                            if (!all) return;
                            for (const render::Frame& frame : r.frames) {
                              rgb.insert(rgb.end(), frame.rgb.begin(), frame.rgb.end());
                              ids.insert(ids.end(), frame.ids.begin(), frame.ids.end());
                            }
                          });
  }
  const py::ssize_t f = s->futures, t = s->frames, n = s->objects, g = s->grid;
  const py::ssize_t h = s->height, wd = s->width;
  py::dict out;
  out["image"] = ToNumpy(std::move(s->image), {h, wd, 3});
  out["mask"] = ToNumpy(std::move(s->mask), {h, wd});
  out["tracks"] = ToNumpy(std::move(s->tracks), {f, t, g, g, 2});
  out["visible"] = ToNumpy(std::move(s->visible), {f, t, g, g});
  out["query_objects"] = ToNumpy(std::move(s->query_objects), {g, g});
  out["poses"] = ToNumpy(std::move(s->poses), {f, t, n, 7});
  if (all) {
    out["frames"] = ToNumpy(std::move(rgb), {f, t, h, wd, 3});
    out["frame_masks"] = ToNumpy(std::move(ids), {f, t, h, wd});
  }
  out["spec"] = JsonToPython(s->scene_json.dump());
  return out;
}

}  // namespace

void BindGenerate(py::module_& m) {
  m.def("generate_scene", &GenerateScene, py::arg("seed"), py::arg("scene_index"),
        py::arg("split") = "train", py::arg("preset") = "movi-a", py::arg("futures") = 1,
        py::arg("engine") = "bullet", py::arg("frames") = "first", py::arg("resolution") = 256,
        py::arg("grid") = 32, py::arg("frames_per_future") = 24,
        R"doc(Generates one scene in memory: what generate-dataset writes for it, byte for byte.

seed:        the dataset seed (generate-dataset --seed)
scene_index: the scene's index in its split (0..99999)
split, preset, futures, engine, resolution, grid, frames_per_future: as generate-dataset's
             flags of the same names
frames:      "first" or "none" (frame 0 only), or "all" (every frame of every future)

Returns a dict of NumPy arrays, each equal to the file generate-dataset writes:
image uint8 [H, W, 3] (image.png), mask uint8 [H, W] (mask.png), tracks float32
[F, T, G, G, 2], visible uint8 [F, T, G, G], query_objects uint8 [G, G], poses float32
[F, T, N, 7]; with frames="all" also frames uint8 [F, T, H, W, 3] and frame_masks uint8
[F, T, H, W] (frames/fFFF/rgb_TTTTT.png, mask_TTTTT.png); and spec, scene.json as a dict.
Thread-safe: the GIL is released while the scene is made, and each thread reuses one
engine and one OSMesa context. Bad arguments raise ValueError.)doc");
  m.def(
      "_forget_thread_worker",
      [] {
        // in a forked child: the parent's worker (its OSMesa context) is not ours to free
        (void)t_worker.release();
      },
      "Drops this thread's cached worker without freeing it (after fork, internal).");
}

}  // namespace ft::python
