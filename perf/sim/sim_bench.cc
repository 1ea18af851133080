// Physics-only rollouts per second for each compiled-in engine: movi-a scenes (3-10
// objects), 24 frames of 20 steps at 1/240 s, one thread. Run: build/perf/sim_bench
#include <benchmark/benchmark.h>

#include <vector>

#include "core/rng.h"
#include "scenes/preset.h"
#include "scenes/scene_sampler.h"
#include "sim/engine_registry.h"
#include "sim/future_rollout.h"

namespace {

void BM_Rollout(benchmark::State& state, const std::string& engine_name) {
  const ft::scenes::PresetConfig preset = ft::scenes::PresetByName("movi-a");
  std::vector<ft::scenes::SceneSpec> scenes;
  for (int i = 0; i < 64; ++i)
    scenes.push_back(ft::scenes::SampleScene(preset, ft::SceneSeed(1, "bench", i)));
  auto engine = ft::sim::MakeEngine(engine_name);
  std::size_t k = 0;
  for (auto _ : state) {
    const ft::scenes::SceneSpec& s = scenes[k % scenes.size()];
    auto r = ft::sim::RollOutFuture(*engine, s, static_cast<int>(k / scenes.size()));
    benchmark::DoNotOptimize(r.trajectory.data().data());
    ++k;
  }
  state.counters["rollouts/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

const bool kRegistered = [] {
  for (const auto& e : ft::sim::Engines().entries()) {
    benchmark::RegisterBenchmark(("rollout/" + e.name).c_str(), BM_Rollout, e.name)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(2.0);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
