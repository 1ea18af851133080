#include "benchmarks/benchmark_runner.h"

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include "benchmarks/eval_data.h"
#include "benchmarks/external_predictions.h"
#include "benchmarks/leaderboard.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/npy.h"
#include "core/progress.h"
#include "core/rng.h"
#include "core/version.h"
#include "dataset/manifest.h"
#include "metrics/fvmd_features.h"
#include "core/parallel_for.h"
#include "sim/engine_registry.h"

namespace ft::benchmarks {
namespace fs = std::filesystem;

namespace {

constexpr int kCacheFormat = 1;
// tracks drawn per side of the grid in the HTML pictures (at most)
constexpr int kPictureTracksPerSide = 11;

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string Quote(const fs::path& p) { return "'" + p.string() + "'"; }

// One (split, method, scene) unit of work.
struct Task {
  int split = 0;
  int method = 0;
  int scene = 0;
  fs::path npy;   // cached samples
  fs::path meta;  // their key and timing
  OrderedJson key;
  bool cached = false;
  double seconds = 0.0;
};

// The input of every method for one scene (privileged fields added per method).
ForecastInput MakeInput(const EvalSplit& split, const EvalScene& scene, const RunConfig& config) {
  ForecastInput in;
  in.split = split.name;
  in.scene_id = scene.id;
  in.frame0 = &scene.image;
  in.frame1 = scene.frame1 ? &*scene.frame1 : nullptr;
  in.camera = scene.spec.camera;
  in.frames = scene.frames();
  in.grid_y = scene.grid_y();
  in.grid_x = scene.grid_x();
  in.query = QueryGrid(in.camera.width, in.camera.height, in.grid_y, in.grid_x);
  in.samples = config.samples;
  in.seed = DeriveSeed(DeriveSeed(config.seed, HashString(split.name)),
                       static_cast<std::uint64_t>(scene.index));
  return in;
}

// Size and modification time of a file, for cache keys of inputs that live outside the data.
OrderedJson FileStamp(const fs::path& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) return nullptr;
  const auto mtime = fs::last_write_time(path, ec);
  if (ec) return nullptr;
  return {{"size", size},
          {"mtime_ns",
           std::chrono::duration_cast<std::chrono::nanoseconds>(mtime.time_since_epoch()).count()}};
}

OrderedJson CacheKey(const RunConfig& config, const ResolvedMethod& method, const EvalSplit& split,
                     const EvalScene& scene) {
  OrderedJson key = {{"format", kCacheFormat},        {"method", method.spec},
                     {"samples", config.samples},     {"seed", config.seed},
                     {"split", split.name},           {"scene", scene.id},
                     {"scene_seed", scene.spec.seed}, {"fingerprint", scene.fingerprint},
                     {"frames", scene.frames()},      {"grid", {scene.grid_y(), scene.grid_x()}}};
  if (method.reads_files) {
    key["file"] = FileStamp(ExternalPredictionPath(method.dir, split.name, scene.id));
  }
  if (!method.checkpoint.empty()) {
    key["checkpoint"] = {{"dir", method.checkpoint.string()},
                         {"config", FileStamp(method.checkpoint / "config.json")},
                         {"weights", FileStamp(method.checkpoint / "weights.pt")}};
  }
  if (method.name == "nearest-neighbour") key["train_split"] = config.train_split;
  return key;
}

// Whether a finished result with exactly this key is on disk.
bool CacheHit(Task* task, std::int64_t floats) {
  std::error_code ec;
  if (!fs::is_regular_file(task->meta, ec) || !fs::is_regular_file(task->npy, ec)) return false;
  const auto size = fs::file_size(task->npy, ec);
  if (ec || size < static_cast<std::uintmax_t>(floats) * sizeof(float)) return false;
  try {
    const Json meta = ReadJsonFile(task->meta);
    if (Json(task->key) != meta.at("key")) return false;
    task->seconds = meta.value("seconds", 0.0);
  } catch (const std::exception&) {
    return false;  // unreadable or foreign: recompute
  }
  return true;
}

metrics::TrackSetView View(const float* data, std::int64_t k, const EvalScene& s) {
  metrics::TrackSetView v;
  v.data = data;
  v.num_samples = k;
  v.num_frames = s.frames();
  v.grid_h = s.grid_y();
  v.grid_w = s.grid_x();
  return v;
}

// Sample 0 of every stride-th track in both directions, [T, points, 2].
TrackPicture PictureTracks(const float* sample0, int frames, int gy, int gx, int stride) {
  TrackPicture p;
  for (int t = 0; t < frames; ++t) {
    for (int y = stride / 2; y < gy; y += stride) {
      for (int x = stride / 2; x < gx; x += stride) {
        const float* v = sample0 + ((static_cast<std::size_t>(t) * gy + y) * gx + x) * 2;
        p.xy.push_back(v[0]);
        p.xy.push_back(v[1]);
      }
    }
  }
  return p;
}

void RemoveStaleLeaderboard(const fs::path& out) {
  std::error_code ec;
  for (const fs::path& f : LeaderboardFiles(out)) {
    fs::remove(f, ec);
    if (ec)
      throw IoError("run-benchmark: cannot remove the stale " + Quote(f) + ": " + ec.message());
  }
}

void Validate(const RunConfig& config, metrics::FvmdAccel* accel) {
  if (config.data.empty()) throw InputError("--data: a dataset folder is required");
  if (!fs::is_regular_file(config.data / "dataset.json")) {
    throw InputError("--data: " + Quote(config.data) +
                     " is not a dataset (no dataset.json; make one with generate-dataset)");
  }
  if (config.methods.empty()) {
    throw InputError(
        "--methods: at least one method is required (valid: " + Methods().NamesJoined() + ")");
  }
  if (config.samples < 1 || config.samples > 65536) {
    throw InputError("--samples: expected 1..65536 samples per scene, got " +
                     std::to_string(config.samples));
  }
  if (config.threads < 0) {
    throw InputError("--threads: expected 0 (all cores) or a positive count, got " +
                     std::to_string(config.threads));
  }
  if (!metrics::ParseFvmdAccel(config.fvmd_accel, accel)) {
    throw InputError("--fvmd-accel: unknown variant '" + config.fvmd_accel +
                     "', expected one of: reference, second-difference");
  }
  if (config.out.empty()) throw InputError("--out: a report folder is required");
  if (config.pictures < 0) throw InputError("pictures: expected a count >= 0");
}

OrderedJson Versions(const fs::path& data) {
  OrderedJson v;
  v["futuretracks"] = kVersion;
  v["git_commit"] = kGitCommit;
  OrderedJson engines = OrderedJson::object();
  for (const auto& e : sim::Engines().entries()) engines[e.name] = e.factory()->version();
  v["engines"] = engines;
  v["eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
               "." + std::to_string(EIGEN_MINOR_VERSION);
  v["nlohmann_json"] = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                       std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                       std::to_string(NLOHMANN_JSON_VERSION_PATCH);
  const OrderedJson m = dataset::ReadManifest(data / "dataset.json");
  v["dataset_generator"] = m.value("generator", OrderedJson::object());
  OrderedJson renderers = OrderedJson::object();
  for (const auto& [name, split] : m.at("splits").items()) {
    renderers[name] = split.value("render", OrderedJson::object()).value("renderer", "");
  }
  v["dataset_renderer"] = renderers;
  return v;
}

}  // namespace

OrderedJson ToJson(const RunConfig& c) {
  return {{"data", c.data.string()},
          {"methods", c.methods},
          {"samples", c.samples},
          {"splits", c.splits},
          {"out", c.out.string()},
          {"threads", c.threads},
          {"train_split", c.train_split},
          {"checkpoints", c.checkpoints.string()},
          {"fvmd_accel", c.fvmd_accel},
          {"seed", c.seed},
          {"pictures", c.pictures},
          {"skip_unavailable", c.skip_unavailable},
          {"title", c.title}};
}

BenchmarkResult RunBenchmark(const RunConfig& config_in) {
  const auto t0 = Clock::now();
  BenchmarkResult result;
  result.config = config_in;
  RunConfig& config = result.config;
  // a run that fails from here on leaves no leaderboard behind, not even an earlier one
  std::error_code ec;
  if (!config.out.empty() && fs::is_directory(config.out, ec)) RemoveStaleLeaderboard(config.out);
  metrics::FvmdAccel accel = metrics::FvmdAccel::kReference;
  Validate(config, &accel);
  const int threads = ResolveThreads(config.threads);

  fs::create_directories(config.out, ec);
  if (ec || !fs::is_directory(config.out)) {
    throw IoError("--out: cannot create " + Quote(config.out) + (ec ? ": " + ec.message() : ""));
  }

  // splits: as asked, or every split but the training one
  if (config.splits.empty()) {
    for (const std::string& s : ManifestSplits(config.data)) {
      if (s != config.train_split) config.splits.push_back(s);
    }
    if (config.splits.empty()) {
      throw InputError("--data: " + Quote(config.data) + " has no evaluation split (only '" +
                       config.train_split + "'); pass --splits");
    }
  }
  std::vector<EvalSplit> splits;
  for (const std::string& s : config.splits) {
    if (std::count(config.splits.begin(), config.splits.end(), s) > 1) {
      throw InputError("--splits: '" + s + "' is listed twice");
    }
    splits.push_back(LoadEvalSplit(config.data, s));
    const EvalScene& first = splits.back().scenes.front();
    if (static_cast<std::int64_t>(config.samples) * metrics::FvmdClipsPerSample(first.frames()) <
        2) {
      throw InputError("--samples: K = " + std::to_string(config.samples) +
                       " with T = " + std::to_string(first.frames()) +
                       " gives one FVMD clip per scene, expected K >= 2");
    }
  }

  // methods: resolved once, made per worker thread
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
      result.skipped.push_back(spec + ": " + e.what());
    }
  }
  if (methods.empty()) throw InputError("--methods: no method could be run");
  config.methods.clear();
  for (const auto& m : methods) config.methods.push_back(m.spec);

  // external predictions are checked in full before any work starts
  for (const EvalSplit& split : splits) {
    for (const ResolvedMethod& m : methods) {
      if (!m.reads_files) continue;
      for (const EvalScene& scene : split.scenes) {
        ReadExternalPrediction(m.dir, MakeInput(split, scene, config));
      }
    }
  }

  // the (split, method, scene) tasks, and which of them are already done
  std::vector<Task> tasks;
  std::vector<std::size_t> todo;
  for (std::size_t s = 0; s < splits.size(); ++s) {
    for (std::size_t m = 0; m < methods.size(); ++m) {
      for (std::size_t i = 0; i < splits[s].scenes.size(); ++i) {
        const EvalScene& scene = splits[s].scenes[i];
        Task t;
        t.split = static_cast<int>(s);
        t.method = static_cast<int>(m);
        t.scene = static_cast<int>(i);
        const fs::path dir = config.out / "cache" / splits[s].name / scene.id;
        t.npy = dir / (methods[m].slug + ".npy");
        t.meta = dir / (methods[m].slug + ".json");
        t.key = CacheKey(config, methods[m], splits[s], scene);
        const std::int64_t floats =
            std::int64_t{config.samples} * scene.frames() * scene.grid_y() * scene.grid_x() * 2;
        t.cached = CacheHit(&t, floats);
        if (!t.cached) todo.push_back(tasks.size());
        tasks.push_back(std::move(t));
      }
    }
  }
  result.reused = static_cast<int>(tasks.size() - todo.size());
  result.computed = static_cast<int>(todo.size());

  // predictions, on worker threads (each owns its forecasters; results go straight to disk)
  {
    Progress progress("run-benchmark", static_cast<std::int64_t>(todo.size()));
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex error_mu;
    auto work = [&] {
      try {
        std::map<int, std::unique_ptr<Forecaster>> own;
        while (!failed) {
          const std::size_t k = next++;
          if (k >= todo.size()) break;
          Task& task = tasks[todo[k]];
          const EvalSplit& split = splits[task.split];
          const EvalScene& scene = split.scenes[task.scene];
          const ResolvedMethod& method = methods[task.method];
          progress.SetStatus(method.name + " " + split.name + "/" + scene.id);
          std::unique_ptr<Forecaster>& f = own[task.method];
          if (f == nullptr) f = method.make();

          ForecastInput input = MakeInput(split, scene, config);
          if (f->privileged()) input.scene = &scene.spec;
          const auto start = Clock::now();
          const std::vector<float> samples = f->Predict(input);
          task.seconds = SecondsSince(start);
          fs::create_directories(task.npy.parent_path());
          WriteNpy(task.npy, DType::kFloat32,
                   {input.samples, input.frames, input.grid_y, input.grid_x, 2}, samples.data());
          OrderedJson meta = {{"key", task.key}, {"seconds", task.seconds}};
          WriteJsonFile(task.meta, meta);
          progress.Advance();
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mu);
        if (!error) error = std::current_exception();
        failed = true;
      }
    };
    // always worker threads, never the caller's: OSMesa contexts live and die with them
    const int n = std::max(1, std::min<int>(threads, static_cast<int>(todo.size())));
    std::vector<std::thread> pool;
    if (!todo.empty()) {
      for (int i = 0; i < n; ++i) pool.emplace_back(work);
    }
    for (auto& th : pool) th.join();
    progress.Finish();
    if (error) std::rethrow_exception(error);
  }

  // scores per split and method, from the cached samples
  metrics::MetricSuiteOptions suite;
  suite.accel = accel;
  suite.threads = threads;
  for (std::size_t s = 0; s < splits.size(); ++s) {
    const EvalSplit& split = splits[s];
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
    const int stride = std::max(
        1, (std::max(out.grid_y, out.grid_x) + kPictureTracksPerSide - 1) / kPictureTracksPerSide);
    const int shown = std::min<int>(config.pictures, out.scenes);
    for (int i = 0; i < shown; ++i) {
      const EvalScene& scene = split.scenes[i];
      ScenePicture p;
      p.id = scene.id;
      p.image_png = ReadFile(scene.dir / "image.png");
      p.width = scene.image.width;
      p.height = scene.image.height;
      p.frames = scene.frames();
      p.truth = PictureTracks(scene.tracks.Data<float>(), p.frames, out.grid_y, out.grid_x, stride);
      p.points = static_cast<int>(p.truth.xy.size() / 2 / p.frames);
      out.pictures.push_back(std::move(p));
    }

    for (std::size_t m = 0; m < methods.size(); ++m) {
      const ResolvedMethod& method = methods[m];
      MethodScore ms;
      ms.name = method.name;
      ms.spec = method.spec;
      ms.description = method.description;
      ms.privileged = method.privileged;
      ms.floor = method.privileged && !method.engine.empty() && method.engine == split.engine;

      // load this method's samples of every scene
      std::vector<NpyArray> preds;
      std::vector<const Task*> scene_tasks;
      for (const Task& t : tasks) {
        if (t.split != static_cast<int>(s) || t.method != static_cast<int>(m)) continue;
        const EvalScene& scene = split.scenes[t.scene];
        NpyArray a = ReadNpy(t.npy);
        const std::vector<std::int64_t> want = {config.samples, scene.frames(), scene.grid_y(),
                                                scene.grid_x(), 2};
        if (a.dtype != DType::kFloat32 || a.shape != want) {
          throw InputError("run-benchmark: cache file " + Quote(t.npy) + " holds " +
                           DTypeName(a.dtype) + " " + ShapeToString(a.shape) +
                           ", expected float32 " + ShapeToString(want) +
                           "; delete it to recompute");
        }
        preds.push_back(std::move(a));
        scene_tasks.push_back(&t);
      }
      std::vector<metrics::SceneTracks> scenes;
      for (std::size_t i = 0; i < preds.size(); ++i) {
        const EvalScene& scene = split.scenes[scene_tasks[i]->scene];
        metrics::SceneTracks st;
        st.pred = View(preds[i].Data<float>(), config.samples, scene);
        st.gt = View(scene.tracks.Data<float>(), scene.futures(), scene);
        st.objects = scene.objects.data();
        scenes.push_back(st);
      }

      // the split's numbers, then each scene's
      const auto start = Clock::now();
      std::vector<metrics::MetricSuiteResult> per_scene;
      ms.metrics = metrics::ComputeMetricSuite(scenes, suite, &per_scene);
      for (std::size_t i = 0; i < scenes.size(); ++i) {
        SceneScore sc;
        sc.id = split.scenes[scene_tasks[i]->scene].id;
        sc.metrics = per_scene[i];
        sc.predict_seconds = scene_tasks[i]->seconds;
        sc.cached = scene_tasks[i]->cached;
        ms.predict_seconds += sc.predict_seconds;
        ms.cached_scenes += sc.cached ? 1 : 0;
        ms.scenes.push_back(sc);
      }
      ms.score_seconds = SecondsSince(start);

      // sample 0 of the pictured scenes
      for (ScenePicture& p : out.pictures) {
        for (std::size_t i = 0; i < preds.size(); ++i) {
          if (split.scenes[scene_tasks[i]->scene].id != p.id) continue;
          p.methods.push_back(
              PictureTracks(preds[i].Data<float>(), p.frames, out.grid_y, out.grid_x, stride));
        }
      }
      out.methods.push_back(std::move(ms));
    }
    result.splits.push_back(std::move(out));
  }

  // the report
  result.versions = Versions(config.data);
  result.seconds = SecondsSince(t0);
  WriteLeaderboard(result, config.out);
  return result;
}

}  // namespace ft::benchmarks
