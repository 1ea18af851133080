#include "benchmarks/runner/benchmark_runner.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <set>

#include "benchmarks/methods/method_availability.h"
#include "benchmarks/methods/method_registry.h"
#include "benchmarks/runner/eval_data.h"
#include "benchmarks/runner/prediction_cache.h"
#include "benchmarks/runner/run_versions.h"
#include "benchmarks/scoring/method_scoring.h"
#include "benchmarks/scoring/score_arrays.h"
#include "benchmarks/tracking/point_tracking.h"
#include "benchmarks/tracking/tracker_registry.h"
#include "core/error.h"
#include "core/parallel_for.h"
#include "core/progress.h"
#include "core/query_grid.h"
#include "core/rng.h"
#include "dataset/layout.h"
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

// The run's predictions: [split][method][scene]; none for a method not run on the split.
using Plan = std::vector<std::vector<std::vector<ScenePrediction>>>;

// Per split and method, why the method cannot run there ("" when it can: NotRunReason).
using NotRun = std::vector<std::vector<std::string>>;

// One prediction still to make.
struct Todo {
  int split = 0;
  int method = 0;
  int scene = 0;
};

metrics::FvmdAccel Validate(const RunConfig& config) {
  if (config.data.empty()) throw InputError("--data: a dataset folder is required");
  if (config.shard.count < 1 || config.shard.index < 0 ||
      config.shard.index >= config.shard.count) {
    throw InputError("--shard: expected i/N with 0 <= i < N");
  }
  if (!fs::is_regular_file(dataset::ManifestPath(config.data))) {
    throw InputError("--data: " + Quote(config.data) + " is not a dataset (no " +
                     dataset::kManifestJson + "; make one with generate-dataset)");
  }
  if (config.methods.empty()) {
    throw InputError(
        "--methods: at least one method is required (valid: " + Methods().NamesJoined() + ")");
  }
  if (config.samples < 1 || config.samples > 65536) {
    throw InputError("--samples: expected 1..65536 samples per scene, got " +
                     std::to_string(config.samples));
  }
  // --fvmd-accel and --threads as `run-benchmark score` checks them
  const metrics::FvmdAccel accel = CheckScoreOptions(config.fvmd_accel, config.threads);
  if (config.out.empty()) throw InputError("--out: a report folder is required");
  return accel;
}

// The splits to score: as asked (each once), or every split but the training one.
std::vector<std::string> EvalSplitNames(const RunConfig& config,
                                        const dataset::Manifest& manifest) {
  if (!config.splits.empty()) {
    for (const std::string& s : config.splits) {
      if (std::count(config.splits.begin(), config.splits.end(), s) > 1) {
        throw InputError("--splits: '" + s + "' is listed twice");
      }
    }
    return config.splits;
  }
  std::vector<std::string> names;
  for (const std::string& s : manifest.SplitNames()) {
    if (s != config.train_split) names.push_back(s);
  }
  if (names.empty()) {
    throw InputError("--data: " + Quote(config.data) + " has no evaluation split (only '" +
                     config.train_split + "'); pass --splits");
  }
  return names;
}

// Every method spec resolved once (each name once); with skip_unavailable the ones that cannot
// be resolved are noted in *skipped instead.
std::vector<ResolvedMethod> ResolveMethods(const RunConfig& config,
                                           std::vector<std::string>* skipped) {
  MethodContext context;
  context.data = config.data;
  context.train_split = config.train_split;
  context.checkpoints = config.checkpoints;
  std::vector<ResolvedMethod> methods;
  std::set<std::string> names;
  for (const std::string& spec : config.methods) {
    try {
      ResolvedMethod m = ResolveMethod(spec, context);
      if (!names.insert(m.name).second) {
        throw InputError("--methods: '" + m.name + "' is listed twice");
      }
      methods.push_back(std::move(m));
    } catch (const InputError& e) {
      if (!config.skip_unavailable) throw;
      skipped->push_back(spec + ": " + e.what());
    }
  }
  if (methods.empty()) throw InputError("--methods: no method could be run");
  return methods;
}

// The input of `method` for one scene.
ForecastInput MakeInput(const EvalSplit& split, const EvalScene& scene, const RunConfig& config,
                        const MethodInputs& needs) {
  ForecastInput in;
  in.split = split.name;
  in.scene_id = scene.id;
  in.frame0 = &scene.image;
  in.frame1 = needs.frame1 && scene.frame1 ? &*scene.frame1 : nullptr;
  in.camera = scene.spec.camera;
  in.frames = scene.frames();
  in.grid_y = scene.grid_y();
  in.grid_x = scene.grid_x();
  in.query = QueryGrid{in.camera.width, in.camera.height, in.grid_x, in.grid_y}.Points();
  in.samples = config.samples;
  in.seed = SceneSeed(config.seed, split.name, static_cast<std::uint64_t>(scene.index));
  in.scene = needs.scene ? &scene.spec : nullptr;
  return in;
}

// Which method runs on which split, decided from what each reads and each split kept; an
// InputError when no method can run on any split.
NotRun DecideNotRun(const std::vector<EvalSplit>& splits,
                    const std::vector<ResolvedMethod>& methods) {
  NotRun not_run(splits.size(), std::vector<std::string>(methods.size()));
  bool any = false;
  std::string reasons;
  for (std::size_t s = 0; s < splits.size(); ++s) {
    for (std::size_t m = 0; m < methods.size(); ++m) {
      not_run[s][m] = NotRunReason(methods[m], splits[s]);
      any = any || not_run[s][m].empty();
      if (!not_run[s][m].empty()) reasons += (reasons.empty() ? "" : "; ") + not_run[s][m];
    }
  }
  if (!any) throw InputError("--methods: no method can run on the splits asked: " + reasons);
  return not_run;
}

// Every (split, method, scene) with its cache slot, and which of them are already done.
Plan PlanPredictions(const RunConfig& config, const std::vector<EvalSplit>& splits,
                     const std::vector<ResolvedMethod>& methods, const NotRun& not_run,
                     std::vector<Todo>* todo, int* other_shards) {
  long long g = 0;  // the prediction's place in (split, method, scene) order
  Plan plan(splits.size(), std::vector<std::vector<ScenePrediction>>(methods.size()));
  for (std::size_t s = 0; s < splits.size(); ++s) {
    for (std::size_t m = 0; m < methods.size(); ++m) {
      if (!not_run[s][m].empty()) continue;
      for (std::size_t i = 0; i < splits[s].scenes.size(); ++i) {
        const EvalScene& scene = splits[s].scenes[i];
        const ForecastInput input = MakeInput(splits[s], scene, config, methods[m].inputs);
        OrderedJson key = CacheKey(methods[m].spec, config.seed, input, scene.spec.seed,
                                   scene.fingerprint, methods[m].cache_key_fields(input));
        ScenePrediction p{
            static_cast<int>(i),
            CacheEntry(config.out, splits[s].name, scene.id, methods[m].slug, std::move(key),
                       {input.samples, input.frames, input.grid_y, input.grid_x, 2})};
        p.cached = p.cache.Hit(&p.seconds);
        if (!p.cached && config.shard.Owns(g)) {
          todo->push_back({static_cast<int>(s), static_cast<int>(m), p.scene});
        } else if (!p.cached) {
          ++*other_shards;
        }
        ++g;
        plan[s][m].push_back(std::move(p));
      }
    }
  }
  return plan;
}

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
  const metrics::FvmdAccel accel = Validate(config);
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
  std::size_t total = 0;  // predictions of the run
  for (std::size_t s = 0; s < splits.size(); ++s) {
    for (std::size_t m = 0; m < methods.size(); ++m) {
      if (!not_run[s][m].empty()) continue;
      for (const EvalScene& scene : splits[s].scenes) {
        methods[m].check_input(MakeInput(splits[s], scene, config, methods[m].inputs));
      }
      total += splits[s].scenes.size();
    }
    CheckTrackerInputs(splits[s], trackers);
  }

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
