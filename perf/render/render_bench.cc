// Per-stage cost of rendering movi-a rollouts at 256x256, T = 24, and the whole pipeline in
// rollouts/s (targets on a 2-core machine: >= 10 full rollouts/s, >= 30 tracks-only).
//
// Stages: physics (every compiled-in engine), shaded frame (shadow + shaded pass + resolve or
// edge smoothing + readback), label frame (ids + depth), frame-0 ray casts, tracks of a
// 24-frame rollout, PNG encoding at compression 1 (RGB frame and mask). Pipelines: "full" = physics
// + RGB and labels on every frame + tracks + PNG of every frame and mask; "tracks-only" (frames
// "first") = physics + RGB and labels of frame 0 + tracks (their visibility by ray casts).
// A "/threads:2" row runs one RolloutRenderer per thread (one context each), as the dataset
// generator's workers do; its rollouts/s is the machine's throughput.
//
//   build/perf/render_bench --benchmark_counters_tabular=true
//
// Scenes: the first 16 movi-a scenes of seed 1000 + i; futures from the first compiled-in
// engine (Bullet, else ODE), or synthetic motion when none is. FT_BENCH_PRESET (e.g.
// movi-a-ood) draws them from another preset, FT_BENCH_MESH_DIR adds a folder of mesh files to
// its shapes (as --mesh-dir), so the stages can be priced per preset and mesh size.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "core/malloc_policy.h"
#include "core/png.h"
#include "render/rollout_renderer.h"
#include "scenes/preset.h"
#include "scenes/scene_sampler.h"
#include "scenes/shape_pool.h"
#include "sim/engine_registry.h"
#include "sim/future_rollout.h"

namespace ft::render {
namespace {

constexpr int kScenes = 16;
constexpr int kT = 24;

struct Case {
  scenes::SceneSpec scene;
  scenes::Trajectory trajectory;
};

std::string EngineName() {
  const auto& engines = sim::Engines();
  if (engines.Contains("bullet")) return "bullet";
  if (!engines.entries().empty()) return engines.entries().front().name;
  return "";
}

// A fallback rollout without physics: objects slide and fall to rest.
scenes::Trajectory SyntheticTrajectory(const scenes::SceneSpec& scene) {
  scenes::Trajectory trajectory(kT, static_cast<int>(scene.objects.size()));
  for (int i = 0; i < trajectory.objects(); ++i) {
    const auto& o = scene.objects[i];
    for (int t = 0; t < kT; ++t) {
      const double s = t / 12.0;
      Eigen::Vector3d p = o.position + s * Eigen::Vector3d(std::cos(i), std::sin(i), 0);
      p.z() = std::max(0.5 * o.scale, o.position.z() - 5 * s * s);
      trajectory.SetPose(
          t, i, p, Eigen::Quaterniond(Eigen::AngleAxisd(s, Eigen::Vector3d::UnitZ())) * o.rotation);
    }
  }
  return trajectory;
}

const std::vector<Case>& Cases() {
  static const std::vector<Case> cases = [] {
    std::vector<Case> out;
    const char* preset_name = std::getenv("FT_BENCH_PRESET");
    auto preset = scenes::PresetByName(preset_name ? preset_name : "movi-a");
    if (const char* dir = std::getenv("FT_BENCH_MESH_DIR")) preset.mesh_dir = dir;
    const std::vector<scenes::ShapeOption> pool = scenes::BuildShapePool(preset);
    const std::string engine_name = EngineName();
    std::unique_ptr<sim::Engine> engine;
    if (!engine_name.empty()) engine = sim::MakeEngine(engine_name);
    for (int i = 0; i < kScenes; ++i) {
      Case c;
      c.scene = scenes::SampleScene(preset, pool, 1000 + i);
      c.trajectory = engine ? sim::RollOutFuture(*engine, c.scene, 0).trajectory
                            : SyntheticTrajectory(c.scene);
      out.push_back(std::move(c));
    }
    return out;
  }();
  return cases;
}

// One renderer per benchmark thread (each owns its OSMesa context), created on first use.
// FT_BENCH_MSAA and FT_BENCH_SHADOW_MAP override the MSAA samples and shadow map size, to
// price those features.
RolloutRenderer& ThreadRenderer() {
  thread_local std::unique_ptr<RolloutRenderer> renderer;
  if (!renderer) {
    RolloutRendererOptions options;
    if (const char* v = std::getenv("FT_BENCH_MSAA")) options.render.msaa_samples = std::atoi(v);
    if (const char* v = std::getenv("FT_BENCH_SHADOW_MAP")) {
      options.render.shadow_map_size = std::atoi(v);
    }
    renderer = std::make_unique<RolloutRenderer>(options);
  }
  return *renderer;
}

void BM_Physics(benchmark::State& state, const std::string& engine_name) {
  if (!sim::Engines().Contains(engine_name)) {
    state.SkipWithError((engine_name + " not compiled in").c_str());
    return;
  }
  const auto engine = sim::MakeEngine(engine_name);
  int i = 0, future = 0;
  for (auto _ : state) {
    const Case& c = Cases()[i++ % kScenes];
    benchmark::DoNotOptimize(sim::RollOutFuture(*engine, c.scene, ++future));
  }
  state.counters["rollouts/s"] =
      benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_Physics, bullet, std::string("bullet"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Physics, ode, std::string("ode"))->Unit(benchmark::kMillisecond);

// One frame of a scene: with `rgb`, the shadow pass, shaded pass, resolve or smoothing and
// readback plus the label pass; without, the label pass alone (no shading, no MSAA): ids and
// camera z (`depth`: what depth and flow need) or the ids alone (what a mask costs).
void BM_Frame(benchmark::State& state, bool rgb, bool depth) {
  RolloutRenderer& r = ThreadRenderer();
  Frame frame;
  int i = 0;
  for (auto _ : state) {
    const Case& c = Cases()[i++ % kScenes];
    state.PauseTiming();
    r.BeginScene(c.scene);
    state.ResumeTiming();
    r.RenderFrame(c.trajectory, kT - 1, rgb, true, depth, &frame);
  }
}
BENCHMARK_CAPTURE(BM_Frame, RgbAndLabels, true, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Frame, LabelsOnly, false, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Frame, IdsOnly, false, false)->Unit(benchmark::kMillisecond);

// A worker's start: a new RolloutRenderer (an OSMesa context, once the library is loaded: its
// screen, the GLSL programs) and its first frame with RGB and labels (the shader variants
// llvmpipe makes on first use, from Mesa's shader cache when it has them). The generator pays
// this once per worker and run.
void BM_WorkerStart(benchmark::State& state) {
  ThreadRenderer();  // the library loaded and its first copy in use, as in a running generator
  const Case& c = Cases()[0];
  Frame frame;
  for (auto _ : state) {
    RolloutRenderer r;
    r.BeginScene(c.scene);
    r.RenderFrame(c.trajectory, 1, true, true, false, &frame);
  }
}
BENCHMARK(BM_WorkerStart)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_FrameZeroRayCasts(benchmark::State& state) {
  MeshLibrary meshes;
  const TrackOptions options;
  int i = 0;
  for (auto _ : state) {
    const Case& c = Cases()[i++ % kScenes];
    state.PauseTiming();
    meshes.SetSceneMeshes(c.scene);
    state.ResumeTiming();
    const Camera camera(c.scene.camera);
    benchmark::DoNotOptimize(
        CastQueryPoints(camera, c.scene, meshes, PosesAt(c.trajectory, 0), options));
  }
}
BENCHMARK(BM_FrameZeroRayCasts)->Unit(benchmark::kMillisecond);

// Projection and visibility (ray casts) of the 32x32 grid over 24 frames, per rollout, the
// scenes in turn (their frame-0 casts, measured above, outside the timing).
void BM_Tracks(benchmark::State& state) {
  RolloutRenderer& r = ThreadRenderer();
  int i = 0;
  for (auto _ : state) {
    const Case& c = Cases()[i++ % kScenes];
    state.PauseTiming();
    r.BeginScene(c.scene);
    r.FrameZeroQueryPoints(c.trajectory);
    state.ResumeTiming();
    benchmark::DoNotOptimize(r.ComputeTracks(c.trajectory));
  }
}
BENCHMARK(BM_Tracks)->Unit(benchmark::kMillisecond);

// PNG encoding of one rendered frame's RGB image (`rgb`) or its instance mask, as the
// generator writes them (zlib level 1); reports the encoded size.
void BM_Png(benchmark::State& state, bool rgb) {
  RolloutRenderer& r = ThreadRenderer();
  const Case& c = Cases()[1];
  r.BeginScene(c.scene);
  Frame frame;
  r.RenderFrame(c.trajectory, kT - 1, rgb, true, true, &frame);
  const std::uint8_t* pixels = rgb ? frame.rgb.data() : frame.ids.data();
  std::size_t bytes = 0;
  for (auto _ : state) {
    bytes = EncodePng(pixels, 256, 256, rgb ? 3 : 1, {1}).size();
  }
  state.counters["bytes"] = bytes;
}
BENCHMARK_CAPTURE(BM_Png, Rgb, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Png, Mask, false)->Unit(benchmark::kMillisecond);

// The generator's per-future work; `physics` adds the simulation of the future.
void Pipeline(benchmark::State& state, FrameSet frames, bool physics) {
  RolloutRenderer& r = ThreadRenderer();
  std::unique_ptr<sim::Engine> engine;
  if (physics && !EngineName().empty()) engine = sim::MakeEngine(EngineName());
  RenderedRollout out;
  int i = static_cast<int>(state.thread_index()) * 7, future = 1;
  std::size_t bytes = 0;
  for (auto _ : state) {
    const Case& c = Cases()[i++ % kScenes];
    r.BeginScene(c.scene);
    const scenes::Trajectory trajectory =
        engine ? sim::RollOutFuture(*engine, c.scene, future++).trajectory : c.trajectory;
    r.RenderRollout(trajectory, {frames, frames, false}, &out);  // as the generator: masks only
    for (int t = 0; t < kT; ++t) {
      if (!out.frames[t].rgb.empty()) {
        bytes += EncodePng(out.frames[t].rgb.data(), 256, 256, 3, {1}).size();
        bytes += EncodePng(out.frames[t].ids.data(), 256, 256, 1, {1}).size();
      }
    }
  }
  state.counters["rollouts/s"] =
      benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
  state.counters["png_kB"] = benchmark::Counter(bytes / 1e3 / state.iterations());
}
void BM_FullRollout(benchmark::State& state) { Pipeline(state, FrameSet::kAll, true); }
void BM_TracksOnlyRollout(benchmark::State& state) { Pipeline(state, FrameSet::kFirst, true); }
void BM_FullRolloutNoPhysics(benchmark::State& state) { Pipeline(state, FrameSet::kAll, false); }
void BM_TracksOnlyRolloutNoPhysics(benchmark::State& state) {
  Pipeline(state, FrameSet::kFirst, false);
}
BENCHMARK(BM_FullRolloutNoPhysics)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TracksOnlyRolloutNoPhysics)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FullRollout)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2);
BENCHMARK(BM_TracksOnlyRollout)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Threads(1)
    ->Threads(2);

}  // namespace
}  // namespace ft::render

int main(int argc, char** argv) {
  ft::KeepLargeBuffersInHeap();  // as generate-dataset (core/malloc_policy.h)
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  ft::render::Cases();  // physics for the fixed cases, outside every timing
  benchmark::AddCustomContext("renderer", ft::render::ThreadRenderer().renderer_info());
  benchmark::AddCustomContext("engine", ft::render::EngineName());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
