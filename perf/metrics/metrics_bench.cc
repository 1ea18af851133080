// Timings of the metric suite on synthetic splits:
//   BM_MetricSuite/paper_split: every metric for one method on the paper-size evaluation split
//     (16 scenes, 64 predicted and 64 true futures, 32 x 32 grid, T = 24), objects included.
//     Target <= 10 s on 2 cores.
//   BM_Fvmd/three_scenes: the FVMD of 3 scenes x 20 futures on a 20 x 20 grid (T = 24), the
//     case the public Python code needs ~13 s for. Target < 0.5 s.
// plus a per-metric breakdown of the paper split. Run with --benchmark_repetitions=N to get
// medians; `threads` is the worker count passed to the library.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "metrics/bootstrap.h"
#include "metrics/energy_distance.h"
#include "metrics/fvmd.h"
#include "metrics/lrtl.h"
#include "metrics/metric_suite.h"
#include "metrics/pairwise_mse.h"

namespace {

using ft::metrics::FvmdAccel;
using ft::metrics::TrackSetView;

// A synthetic split: per scene, a few rectangular objects over a static floor; every future
// moves each object rigidly (velocity and spin random walks) with a little per-point jitter,
// so futures differ the way simulated rollouts do. Pixels on a 256 x 256 image.
struct Split {
  std::int64_t scenes, k_pred, k_gt, frames, grid;
  std::vector<float> pred, gt;        // [S, K, T, G, G, 2]
  std::vector<std::int32_t> objects;  // [S, G, G]

  Split(std::int64_t s, std::int64_t kp, std::int64_t kg, std::int64_t t, std::int64_t g)
      : scenes(s), k_pred(kp), k_gt(kg), frames(t), grid(g) {
    std::mt19937_64 rng(20240611);
    objects.assign(static_cast<std::size_t>(s * g * g), 0);
    for (std::int64_t sc = 0; sc < s; ++sc) {
      std::int32_t* ids = objects.data() + sc * g * g;
      for (int o = 1; o <= 6; ++o) {
        std::uniform_int_distribution<std::int64_t> size(g / 8, g / 3), pos(0, g - 1);
        const std::int64_t h = size(rng), w = size(rng), y0 = pos(rng), x0 = pos(rng);
        for (std::int64_t y = y0; y < std::min(g, y0 + h); ++y) {
          for (std::int64_t x = x0; x < std::min(g, x0 + w); ++x) ids[y * g + x] = o;
        }
      }
    }
    pred = Futures(kp, rng);
    gt = Futures(kg, rng);
  }

  std::vector<float> Futures(std::int64_t k, std::mt19937_64& rng) const {
    std::normal_distribution<double> normal(0.0, 1.0);
    const std::int64_t g = grid, points = g * g;
    std::vector<float> out(static_cast<std::size_t>(scenes * k * frames * points * 2));
    std::vector<double> x(points), y(points);
    for (std::int64_t sc = 0; sc < scenes; ++sc) {
      const std::int32_t* ids = objects.data() + sc * points;
      for (std::int64_t f = 0; f < k; ++f) {
        double vx[7] = {}, vy[7] = {}, spin[7] = {};
        for (std::int64_t p = 0; p < points; ++p) {
          x[p] = 8.0 + 240.0 * (p % g) / (g - 1);
          y[p] = 8.0 + 240.0 * (p / g) / (g - 1);
        }
        for (std::int64_t t = 0; t < frames; ++t) {
          if (t > 0) {
            for (int o = 1; o <= 6; ++o) {
              vx[o] += 0.8 * normal(rng);
              vy[o] += 0.8 * normal(rng) + 0.3;  // a little gravity
              spin[o] += 0.01 * normal(rng);
            }
            double cx[7] = {}, cy[7] = {}, n[7] = {};
            for (std::int64_t p = 0; p < points; ++p) {
              cx[ids[p]] += x[p];
              cy[ids[p]] += y[p];
              n[ids[p]] += 1.0;
            }
            for (std::int64_t p = 0; p < points; ++p) {
              const int o = ids[p];
              if (o == 0) {
                x[p] += 0.05 * normal(rng);
                y[p] += 0.05 * normal(rng);
                continue;
              }
              const double rx = x[p] - cx[o] / n[o], ry = y[p] - cy[o] / n[o];
              const double c = std::cos(spin[o]), s = std::sin(spin[o]);
              x[p] += (c - 1.0) * rx - s * ry + vx[o] + 0.1 * normal(rng);
              y[p] += s * rx + (c - 1.0) * ry + vy[o] + 0.1 * normal(rng);
            }
          }
          float* frame = out.data() + ((sc * k + f) * frames + t) * points * 2;
          for (std::int64_t p = 0; p < points; ++p) {
            frame[2 * p] = static_cast<float>(x[p]);
            frame[2 * p + 1] = static_cast<float>(y[p]);
          }
        }
      }
    }
    return out;
  }

  TrackSetView View(const std::vector<float>& data, std::int64_t k, std::int64_t s) const {
    TrackSetView v{nullptr, k, frames, grid, grid};
    v.data = data.data() + s * v.NumFloats();
    return v;
  }
  std::vector<ft::metrics::SceneTracks> Scenes() const {
    std::vector<ft::metrics::SceneTracks> out;
    for (std::int64_t s = 0; s < scenes; ++s) {
      out.push_back({View(pred, k_pred, s), View(gt, k_gt, s), objects.data() + s * grid * grid});
    }
    return out;
  }
};

const Split& PaperSplit() {
  static const auto* split = new Split(16, 64, 64, 24, 32);
  return *split;
}

const Split& ThreeScenes() {
  static const auto* split = new Split(3, 20, 20, 24, 20);
  return *split;
}

// Whole suite; args: threads, accel (0 reference, 1 second-difference).
void BM_MetricSuite(benchmark::State& state) {
  const Split& split = PaperSplit();
  ft::metrics::MetricSuiteOptions options;
  options.threads = static_cast<int>(state.range(0));
  options.accel = state.range(1) == 0 ? FvmdAccel::kReference : FvmdAccel::kSecondDifference;
  for (auto _ : state) {
    const auto result = ft::metrics::ComputeMetricSuite(split.Scenes(), options);
    benchmark::DoNotOptimize(result.fvmd);
    state.counters["fvmd"] = result.fvmd;
  }
}
BENCHMARK(BM_MetricSuite)
    ->Name("BM_MetricSuite/paper_split")
    ->ArgNames({"threads", "accel"})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({1, 0})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

// FVMD alone on 3 scenes x 20 futures (20 x 20, T = 24); arg 2: 0 fvmd only, 1 with fvmd_s.
void BM_Fvmd(benchmark::State& state) {
  const Split& split = ThreeScenes();
  std::vector<TrackSetView> pred, gt;
  for (std::int64_t s = 0; s < split.scenes; ++s) {
    pred.push_back(split.View(split.pred, split.k_pred, s));
    gt.push_back(split.View(split.gt, split.k_gt, s));
  }
  ft::metrics::FvmdOptions options;
  options.threads = static_cast<int>(state.range(0));
  options.per_scene = state.range(1) == 1;
  for (auto _ : state) {
    const auto result = ft::metrics::ComputeFvmd(pred, gt, options);
    benchmark::DoNotOptimize(result.fvmd);
  }
}
BENCHMARK(BM_Fvmd)
    ->Name("BM_Fvmd/three_scenes")
    ->ArgNames({"threads", "with_fvmd_s"})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Breakdown of the paper split on `threads` workers: one timed run on 2 threads each.
void OnePaperRunOnTwoThreads(benchmark::internal::Benchmark* b) {
  b->ArgName("threads")->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
}

void BM_PaperFvmd(benchmark::State& state) {
  const Split& split = PaperSplit();
  std::vector<TrackSetView> pred, gt;
  for (const auto& s : split.Scenes()) {
    pred.push_back(s.pred);
    gt.push_back(s.gt);
  }
  ft::metrics::FvmdOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(ft::metrics::ComputeFvmd(pred, gt, options).fvmd);
}
BENCHMARK(BM_PaperFvmd)->Apply(OnePaperRunOnTwoThreads);

// Times `per_scene(scene, threads)` over every scene of the paper split.
template <typename PerScene>
void TimePaperScenes(benchmark::State& state, PerScene per_scene) {
  const auto scenes = PaperSplit().Scenes();
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    for (const auto& s : scenes) per_scene(s, threads);
  }
}

void BM_PaperPairwiseMse(benchmark::State& state) {
  TimePaperScenes(state, [](const auto& s, int threads) {
    benchmark::DoNotOptimize(ft::metrics::ComputePairwiseMse(s.pred, s.gt, threads).values);
  });
}
BENCHMARK(BM_PaperPairwiseMse)->Apply(OnePaperRunOnTwoThreads);

// The energy distance: the cross matrix and both within-set matrices of every scene.
void BM_PaperEnergyDistance(benchmark::State& state) {
  TimePaperScenes(state, [](const auto& s, int threads) {
    benchmark::DoNotOptimize(ft::metrics::EnergyDistance(s.pred, s.gt, threads));
  });
}
BENCHMARK(BM_PaperEnergyDistance)->Apply(OnePaperRunOnTwoThreads);

// The bootstrap intervals of one per-scene metric over the paper split's 16 scenes.
void BM_BootstrapInterval(benchmark::State& state) {
  std::vector<double> values(16);
  for (std::size_t s = 0; s < values.size(); ++s) values[s] = 100.0 + static_cast<double>(s * s);
  for (auto _ : state) {
    const ft::metrics::SceneBootstrap bootstrap(16);
    benchmark::DoNotOptimize(ft::metrics::PercentileInterval(bootstrap.Means(values)).lo);
  }
}
BENCHMARK(BM_BootstrapInterval)->Unit(benchmark::kMillisecond);

void BM_PaperLrtl(benchmark::State& state) {
  TimePaperScenes(state, [](const auto& s, int threads) {
    benchmark::DoNotOptimize(ft::metrics::LrtlValues(s.pred, s.objects, threads).size());
  });
}
BENCHMARK(BM_PaperLrtl)->Apply(OnePaperRunOnTwoThreads);

}  // namespace

BENCHMARK_MAIN();
