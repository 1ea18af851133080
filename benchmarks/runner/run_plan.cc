#include "benchmarks/runner/run_plan.h"

#include <algorithm>
#include <set>

#include "benchmarks/methods/method_availability.h"
#include "benchmarks/methods/method_registry.h"
#include "benchmarks/scoring/score_arrays.h"
#include "core/error.h"
#include "core/query_grid.h"
#include "core/rng.h"
#include "dataset/layout.h"

namespace ft::benchmarks {
namespace fs = std::filesystem;

namespace {

std::string Quote(const fs::path& p) { return "'" + p.string() + "'"; }

}  // namespace

metrics::FvmdAccel ValidateRunConfig(const RunConfig& config) {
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

std::size_t CheckMethodInputs(const RunConfig& config, const std::vector<EvalSplit>& splits,
                              const std::vector<ResolvedMethod>& methods, const NotRun& not_run) {
  std::size_t total = 0;
  for (std::size_t s = 0; s < splits.size(); ++s) {
    for (std::size_t m = 0; m < methods.size(); ++m) {
      if (!not_run[s][m].empty()) continue;
      for (const EvalScene& scene : splits[s].scenes) {
        methods[m].check_input(MakeInput(splits[s], scene, config, methods[m].inputs));
      }
      total += splits[s].scenes.size();
    }
  }
  return total;
}

}  // namespace ft::benchmarks
