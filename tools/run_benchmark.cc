// run-benchmark: the benchmark's command line.
//   run-benchmark                      the embedded default: generates (once) a small eval set
//                                      into .cache/futuretracks/default-eval, runs every
//                                      built-in method, writes ./leaderboard
//   run-benchmark --data DIR --methods a,b,c [--samples K] [--splits eval-id,...]
//                 [--out REPORT_DIR] [--threads N] [--train-split train] [--seed S]
//                 [--clip-margin M|none]
//                                      scores the methods on a dataset (docs/benchmark.md)
//   run-benchmark --list               the methods compiled into this build
//   run-benchmark score --gt GT.npy --pred PRED.npy [--objects OBJ.npy]
//                       [--fvmd-accel reference|second-difference] [--clip-frame W,H
//                       [--clip-margin M]] --json OUT.json [--threads N]
//                                      scores arrays of forecasts (docs/metrics.md)
//   run-benchmark track-score --gt-tracks G --gt-visible GV --pred-tracks P --pred-visible PV
//                             --json OUT [--size W,H] [--subset all|moving]
//                                      TAP-Vid metrics of point-tracking arrays (docs/tapvid.md)
// The leaderboard files are written here, once a run succeeded; the stale ones of an earlier
// run are removed before it starts, so a failed run never leaves a leaderboard behind.
// Exit codes (core/tool_main.h): 0 success, 2 bad input, 1 internal error.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "benchmarks/methods/method_registry.h"
#include "benchmarks/runner/benchmark_runner.h"
#include "benchmarks/runner/default_benchmark.h"
#include "benchmarks/scoring/score_arrays.h"
#include "benchmarks/tracking/track_score.h"
#include "benchmarks/tracking/tracker_registry.h"
#include "core/error.h"
#include "core/malloc_policy.h"
#include "core/progress.h"
#include "core/shard.h"
#include "core/stop_signal.h"
#include "core/tool_main.h"
#include "core/version.h"
#include "core/writer_lock.h"
#include "dataset/manifest.h"
#include "reports/leaderboard.h"
#include "tools/parse_flags.h"

namespace {

namespace fs = std::filesystem;
constexpr const char* kName = "run-benchmark";
constexpr const char* kDefaultTitle = "futuretracks leaderboard (embedded default)";

void PrintMethods() {
  for (const auto& e : ft::benchmarks::Methods().entries()) {
    std::cout << e.name << "\t" << e.description << "\n";
  }
  std::cout << "\npoint trackers (--trackers):\n";
  for (const auto& e : ft::benchmarks::Trackers().entries()) {
    std::cout << e.name << "\t" << e.description << "\n";
  }
}

// Runs `run` (the benchmark, or the embedded default) and writes its leaderboard into `out`,
// only once it succeeded; a stale leaderboard there is removed first. `out` is held whole
// meanwhile (core/writer_lock.h).
template <typename Run>
void RunAndReport(const fs::path& out, const ft::reports::ReportOptions& options, Run run) {
  ft::reports::CheckReportOptions(options);
  const ft::WriterLock lock(out);
  ft::reports::RemoveLeaderboard(out);
  const ft::reports::Report report = ft::reports::MakeReport(run(), options);
  ft::reports::WriteLeaderboard(report, out);

  const ft::benchmarks::BenchmarkResult& r = report.result;
  for (const std::string& w : r.warnings) std::cerr << kName << ": warning: " << w << "\n";
  std::cout << ft::reports::LeaderboardMarkdown(report) << "\n";
  std::cout << "leaderboard written to " << fs::absolute(out).lexically_normal().string()
            << "/leaderboard.{md,csv,json,html} in " << ft::FormatDuration(r.seconds) << " ("
            << r.computed << " predictions computed, " << r.reused << " reused)\n";
}

// The benchmark itself: its flags, straight into the config structs.
struct RunFlags {
  ft::benchmarks::RunConfig run;
  ft::benchmarks::DefaultBenchmarkConfig def;
  ft::reports::ReportOptions report;
  std::string data, out, cache, shard, trackers, clip_margin;
  bool list = false;
};

void AddRunFlags(CLI::App& app, RunFlags& f) {
  app.add_option("--data", f.data,
                 "dataset root (holds dataset.json); without it: the embedded default");
  app.add_option("--methods", f.run.methods,
                 "comma-separated methods of: " + ft::benchmarks::Methods().NamesJoined() +
                     " (--list describes them)")
      ->delimiter(',');
  app.add_option("--trackers", f.trackers,
                 "comma-separated built-in point trackers of the point-tracking table, or none "
                 "(default: static,dis-flow; external ones: external-tracker:NAME=DIR in "
                 "--methods)");
  app.add_option("--samples", f.run.samples, "samples K per scene")->capture_default_str();
  app.add_option("--splits", f.run.splits,
                 "comma-separated splits (default: all but the train split)")
      ->delimiter(',');
  app.add_option("--out", f.out, "report folder (default: leaderboard)");
  app.add_option("--threads", f.run.threads, "worker threads, 0 = all cores")
      ->capture_default_str();
  app.add_option("--train-split", f.run.train_split, "nearest-neighbour's retrieval split")
      ->capture_default_str();
  app.add_option("--checkpoints", f.run.checkpoints,
                 "folder of LibTorch checkpoints <dir>/<method> (default: the shipped ones)");
  app.add_option("--fvmd-accel", f.run.fvmd_accel,
                 "FVMD acceleration: reference | second-difference")
      ->capture_default_str();
  app.add_option("--seed", f.run.seed, "benchmark seed")->capture_default_str();
  app.add_option("--clip-margin", f.clip_margin,
                 "out-of-frame convention: clamp every coordinate to the frame extended by M "
                 "frame sizes on every side before scoring (default 1: [-W, 2W] x [-H, 2H]), "
                 "or none");
  app.add_option("--pictures", f.report.pictures, "scenes per split drawn in the HTML report")
      ->capture_default_str();
  app.add_option("--cache", f.cache,
                 "embedded default only: where its data is generated (default: "
                 ".cache/futuretracks/default-eval)");
  app.add_option("--shard", f.shard,
                 "i/N: make only this share of the predictions into --out's cache and write no "
                 "leaderboard; a final run without --shard scores them all");
  app.add_flag("--list", f.list, "list the methods compiled into this build, then exit");
}

// No --data: the embedded default, to which only the output, cache and thread flags apply.
void RunDefault(const CLI::App& app, RunFlags& f) {
  for (const char* flag :
       {"--methods", "--samples", "--splits", "--train-split", "--shard", "--checkpoints",
        "--fvmd-accel", "--seed", "--pictures", "--trackers", "--clip-margin"}) {
    if (app.count(flag) > 0) {
      throw ft::InputError(std::string(flag) +
                           " needs --data (without --data run-benchmark runs "
                           "the embedded default)");
    }
  }
  if (!f.out.empty()) f.def.out = f.out;
  if (!f.cache.empty()) f.def.cache = f.cache;
  f.def.threads = f.run.threads;
  f.report.title = kDefaultTitle;
  std::cout << "run-benchmark: embedded default; data cached in "
            << fs::absolute(f.def.cache).lexically_normal().string()
            << " (generated on the first run, reused after)\n"
            << std::flush;
  RunAndReport(f.def.out, f.report, [&] { return ft::benchmarks::RunDefaultBenchmark(f.def); });
}

// --data: the methods on that dataset, or with --shard one share of their predictions.
void RunOnData(const CLI::App& app, RunFlags& f) {
  if (!f.cache.empty()) {
    throw ft::InputError("--cache applies only to the embedded default (no --data)");
  }
  const ft::dataset::ManifestSnapshot one_state;  // of a dataset extended meanwhile
  ft::benchmarks::RunConfig& run = f.run;
  run.data = f.data;
  if (!f.out.empty()) run.out = f.out;
  if (!f.clip_margin.empty()) run.clip_margin = ft::benchmarks::ParseClipMargin(f.clip_margin);
  if (app.count("--trackers") > 0) run.trackers = ft::benchmarks::ParseTrackerList(f.trackers);
  if (f.shard.empty()) {
    RunAndReport(run.out, f.report, [&] { return ft::benchmarks::RunBenchmark(run); });
    return;
  }
  run.shard = ft::ParseShard(f.shard);
  const ft::WriterLock lock(run.out, run.shard);  // the shard's part of the shared --out
  const ft::benchmarks::BenchmarkResult r = ft::benchmarks::RunBenchmark(run);
  std::cout << "shard " << f.shard << ": " << r.computed << " predictions computed, " << r.reused
            << " reused, " << r.other_shards << " left to other shards, in "
            << ft::FormatDuration(r.seconds) << "; cache in "
            << fs::absolute(run.out).lexically_normal().string()
            << " (run without --shard to write the leaderboard)\n";
}

// `run-benchmark score`: arrays of forecasts (docs/metrics.md).
struct ScoreFlags {
  CLI::App* command = nullptr;
  ft::benchmarks::ScoreConfig config;
  std::string gt, pred, objects, json, clip_frame, clip_margin;
};

void AddScoreCommand(CLI::App& app, ScoreFlags& f) {
  CLI::App* score = app.add_subcommand(
      "score",
      "Score predicted track grids against ground-truth futures (.npy arrays) and "
      "write the metrics as JSON");
  f.command = score;
  score->footer(ft::ExitCodeHelp());
  score->add_option("--gt", f.gt, "ground-truth futures, float32 [S, K, T, Gy, Gx, 2]")->required();
  score->add_option("--pred", f.pred, "predicted samples, float32 [S, K, T, Gy, Gx, 2]")
      ->required();
  score->add_option("--objects", f.objects,
                    "frame-0 object ids, integer [S, Gy, Gx]; enables lrtl");
  score
      ->add_option("--fvmd-accel", f.config.fvmd_accel,
                   "FVMD acceleration: reference (the public code) or second-difference "
                   "(the paper's text)")
      ->capture_default_str();
  score->add_option("--clip-frame", f.clip_frame,
                    "W,H: clamp every coordinate to this frame (pixels) extended by --clip-margin "
                    "frame sizes on every side before scoring (default: the arrays as given)");
  score->add_option(
      "--clip-margin", f.clip_margin,
      "with --clip-frame: the margin in frame sizes (default 1: [-W, 2W] x [-H, 2H])");
  score->add_option("--json", f.json, "output report (written atomically)")->required();
  score->add_option("--threads", f.config.threads, "worker threads, 0 = all cores")
      ->capture_default_str();
}

void RunScoreCommand(ScoreFlags& f) {
  f.config.gt = f.gt;
  f.config.pred = f.pred;
  f.config.objects = f.objects;
  f.config.json = f.json;
  f.config.clip = ft::benchmarks::ClipFromFlags(f.clip_frame, f.clip_margin);
  ft::benchmarks::RunScore(f.config);
}

// `run-benchmark track-score`: arrays of point tracks, the TAP-Vid metrics (docs/tapvid.md).
CLI::App* AddTrackScoreCommand(CLI::App& app, ft::benchmarks::TrackScoreConfig& track) {
  CLI::App* c =
      app.add_subcommand("track-score",
                         "Score a point tracker's tracks against true ones (.npy arrays) with the "
                         "TAP-Vid metrics and write them as JSON");
  c->footer(ft::ExitCodeHelp());
  c->add_option("--gt-tracks", track.gt_tracks, "true tracks, float32 [V, T, Gy, Gx, 2]")
      ->required();
  c->add_option("--gt-visible", track.gt_visible, "true visibility, uint8 [V, T, Gy, Gx]")
      ->required();
  c->add_option("--pred-tracks", track.pred_tracks, "tracked, float32 [V, T, Gy, Gx, 2]")
      ->required();
  c->add_option("--pred-visible", track.pred_visible, "tracked, uint8 [V, T, Gy, Gx]")->required();
  c->add_option("--json", track.json, "output report (written atomically)")->required();
  c->add_option("--size", track.size,
                "W,H: the frame size of the pixels (default 256,256; thresholds are in "
                "pixels of a 256 x 256 frame)");
  c->add_option("--subset", track.subset, "all | moving (points that truly move)")
      ->capture_default_str();
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  // the default benchmark and the oracle render (core/malloc_policy.h)
  ft::InstallStopHandlers();  // SIGINT, SIGTERM: a clean stop (core/stop_signal.h)
  ft::KeepLargeBuffersInHeap();
  CLI::App app{
      "futuretracks benchmark: run forecasters on a dataset and write a leaderboard; "
      "with no arguments, the embedded default",
      kName};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", std::string("futuretracks run-benchmark ") + ft::kVersion);
  app.footer(ft::ExitCodeHelp());
  RunFlags run;
  AddRunFlags(app, run);
  ScoreFlags score;
  AddScoreCommand(app, score);
  ft::benchmarks::TrackScoreConfig track;
  CLI::App* track_score = AddTrackScoreCommand(app, track);

  if (const std::optional<int> exit = ft::tools::ParseFlags(app, argc, argv, kName)) return *exit;

  return ft::RunToolBody(kName, [&] {
    if (*score.command) {
      RunScoreCommand(score);
    } else if (*track_score) {
      ft::benchmarks::RunTrackScore(track);
    } else if (run.list) {
      PrintMethods();
    } else if (run.data.empty()) {
      RunDefault(app, run);
    } else {
      RunOnData(app, run);
    }
    return ft::kExitSuccess;
  });
}
