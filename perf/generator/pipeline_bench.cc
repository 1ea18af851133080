// Whole-pipeline throughput of generate-dataset (physics, rendering, tracks, PNG and .npy
// output, checksums), as rollouts per second of wall time on `--threads` workers:
//   full:        256x256, T = 24, frames all (RGB + mask PNG of every frame) + tracks
//   tracks-only: frames first (frame-0 image and mask only) + tracks for every future
// Run: build/perf/pipeline_bench [--benchmark_repetitions=3]. Set FT_BENCH_THREADS (default 2).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/malloc_policy.h"
#include "generator/generator.h"

namespace {

namespace fs = std::filesystem;

int Threads() {
  const char* t = std::getenv("FT_BENCH_THREADS");
  return t ? std::atoi(t) : 2;
}

void RunPipeline(benchmark::State& state, ft::dataset::FramesKept frames, int scenes, int futures) {
  const fs::path out =
      fs::temp_directory_path() / ("ft_pipeline_bench_" + std::to_string(::getpid()));
  int run = 0;
  for (auto _ : state) {
    fs::remove_all(out);
    ft::generator::GenerateConfig c;
    c.out = out;
    c.split = "eval-id";
    c.scenes = scenes;
    c.futures = futures;
    c.frames = frames;
    c.seed = static_cast<std::uint64_t>(run++);  // fresh scenes each iteration
    c.threads = Threads();
    ft::generator::GenerateDataset(c);
  }
  fs::remove_all(out);
  state.counters["rollouts/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * scenes * futures, benchmark::Counter::kIsRate);
  state.counters["threads"] = Threads();
}

void BM_FullPipeline(benchmark::State& state) {
  RunPipeline(state, ft::dataset::FramesKept::kAll, 4, 8);
}
void BM_TracksOnly(benchmark::State& state) {
  RunPipeline(state, ft::dataset::FramesKept::kFirst, 4, 32);
}

BENCHMARK(BM_FullPipeline)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_TracksOnly)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(2);

}  // namespace

int main(int argc, char** argv) {
  ft::KeepLargeBuffersInHeap();  // as generate-dataset (core/malloc_policy.h)
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
