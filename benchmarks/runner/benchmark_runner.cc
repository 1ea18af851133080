#include "benchmarks/runner/benchmark_runner.h"

#include <algorithm>
#include <chrono>
#include <memory>

#include "benchmarks/methods/method_registry.h"
#include "benchmarks/runner/eval_data.h"
#include "benchmarks/runner/prediction_cache.h"
#include "benchmarks/runner/run_plan.h"
#include "benchmarks/runner/run_versions.h"
#include "benchmarks/scoring/method_scoring.h"
#include "benchmarks/tracking/point_tracking.h"
#include "benchmarks/tracking/tracker_registry.h"
#include "core/error.h"
#include "core/parallel_for.h"
#include "core/progress.h"
#include "dataset/manifest.h"
#include "metrics/fvmd_features.h"

namespace ft::benchmarks {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string Quote(const fs::path& p) { return "'" + p.string() + "'"; }

// Makes the predictions still to do on worker threads; each worker owns one forecaster per
// method (made when it first runs that method) and every result goes straight to the cache.
void Predict(const RunConfig& config, const std::vector<EvalSplit>& splits,
             const std::vector<ResolvedMethod>& methods, const std::vector<Todo>& todo,
             Plan* plan) {
  Progress progress("run-benchmark", static_cast<std::int64_t>(todo.size()));
  using Methods = std::vector<std::unique_ptr<ForecastMethod>>;
  // always worker threads, never the caller's: OSMesa contexts live and die with them
  const ParallelOptions options{config.threads, /*use_caller_thread=*/false};
  ParallelForEach(
      static_cast<std::int64_t>(todo.size()), options, [&](int) { return Methods(methods.size()); },
      [&](Methods& own, std::int64_t k) {
        const Todo& t = todo[static_cast<std::size_t>(k)];
        const EvalSplit& split = splits[t.split];
        const EvalScene& scene = split.scenes[t.scene];
        const ResolvedMethod& method = methods[t.method];
        ScenePrediction& p = (*plan)[t.split][t.method][t.scene];
        progress.SetStatus(method.name + " " + split.name + "/" + scene.id);
        if (own[t.method] == nullptr) own[t.method] = method.make();
        const ForecastInput input = MakeInput(split, scene, config, method.inputs);
        const auto start = Clock::now();
        const std::vector<float> samples = own[t.method]->Predict(input);
        p.seconds = SecondsSince(start);
        p.cache.Write(samples, p.seconds);
        progress.Advance();
      });
  progress.Finish();
}

SplitScore ScoreSplit(const EvalSplit& split, const dataset::DataIdentity& identity,
                      const std::vector<ResolvedMethod>& methods,
                      const std::vector<std::string>& not_run,
                      const std::vector<std::vector<ScenePrediction>>& predictions,
                      const metrics::MetricSuiteOptions& suite) {
  const EvalScene& first = split.scenes.front();
  SplitScore out;
  out.name = split.name;
  out.engine = split.engine;
  out.preset = split.preset;
  out.scenes = static_cast<int>(split.scenes.size());
  out.futures = first.futures();
  out.frames = first.frames();
  out.grid_y = first.grid_y();
  out.grid_x = first.grid_x();
  for (std::size_t m = 0; m < methods.size(); ++m) {
    if (!not_run[m].empty()) {
      out.methods_not_run.push_back(not_run[m]);
      continue;
    }
    out.methods.push_back(ScoreMethod(split, methods[m], predictions[m], suite));
    if (methods[m].trained_on) {
      out.methods.back().trained_on = methods[m].trained_on;
      out.methods.back().data_differences =
          dataset::TrainingDataDifferences(*methods[m].trained_on, identity);
    }
  }
  AddSplitStatistics(metrics::SceneBootstrap(out.scenes), &out);
  return out;
}

}  // namespace

BenchmarkResult RunBenchmark(const RunConfig& config_in) {
  const auto t0 = Clock::now();
  BenchmarkResult result;
  result.config = config_in;
  RunConfig& config = result.config;
  const metrics::FvmdAccel accel = ValidateRunConfig(config);
  const dataset::Manifest manifest = dataset::Manifest::Read(config.data);
  std::error_code ec;
  fs::create_directories(config.out, ec);
  if (ec || !fs::is_directory(config.out)) {
    throw IoError("--out: cannot create " + Quote(config.out) + (ec ? ": " + ec.message() : ""));
  }

  // methods (resolved once, made per worker thread), then the data they read
  config.splits = EvalSplitNames(config, manifest);
  const std::vector<ResolvedMethod> methods = ResolveMethods(config, &result.skipped);
  const std::vector<ResolvedTracker> trackers = ResolveTrackers(config.trackers, config.methods);
  config.methods.clear();
  for (const auto& m : methods) config.methods.push_back(m.spec);
  const bool frame1 = std::any_of(methods.begin(), methods.end(),
                                  [](const ResolvedMethod& m) { return m.inputs.frame1; });
  std::vector<EvalSplit> splits;
  for (const std::string& s : config.splits) {
    splits.push_back(LoadEvalSplit(manifest, s, frame1));
    const int frames = splits.back().scenes.front().frames();
    if (std::int64_t{config.samples} * metrics::FvmdClipsPerSample(frames) < 2) {
      throw InputError("--samples: K = " + std::to_string(config.samples) + " with T = " +
                       std::to_string(frames) + " gives one FVMD clip per scene, expected K >= 2");
    }
  }

  // which method runs on which split, and what each reads, checked in full before any work
  const NotRun not_run = DecideNotRun(splits, methods);
  const std::size_t total = CheckMethodInputs(config, splits, methods, not_run);
  for (const EvalSplit& split : splits) CheckTrackerInputs(split, trackers);

  // the predictions not in the cache yet
  std::vector<Todo> todo;
  Plan plan = PlanPredictions(config, splits, methods, not_run, &todo, &result.other_shards);
  result.computed = static_cast<int>(todo.size());
  result.reused = static_cast<int>(total - todo.size()) - result.other_shards;
  Predict(config, splits, methods, todo, &plan);
  result.versions = RunVersions(manifest);
  if (config.shard.count > 1) {  // a share of the predictions: the unsharded run scores
    result.seconds = SecondsSince(t0);
    return result;
  }

  // scores per split and method, from the cached samples
  metrics::MetricSuiteOptions suite;
  suite.accel = accel;
  suite.threads = ResolveThreads(config.threads);
  for (std::size_t s = 0; s < splits.size(); ++s) {
    const scenes::CameraSpec& camera = splits[s].scenes.front().spec.camera;
    if (config.clip_margin) {
      suite.clip = metrics::ClipWindow::Frame(camera.width, camera.height, *config.clip_margin);
    }
    result.splits.push_back(ScoreSplit(splits[s],
                                       dataset::DataIdentity::OfSplit(manifest, splits[s].name),
                                       methods, not_run[s], plan[s], suite));
    for (const MethodScore& m : result.splits.back().methods) {
      if (m.data_differences.empty()) continue;
      result.warnings.push_back(m.name + " on " + splits[s].name + ": trained on other data (" +
                                dataset::JoinDifferences(m.data_differences) +
                                "); its rows are marked");
    }
    ScoreTrackers(manifest, splits[s], trackers, suite.threads, &result.splits.back());
  }
  result.seconds = SecondsSince(t0);
  return result;
}

}  // namespace ft::benchmarks
