// run-benchmark: the benchmark's command line.
//   run-benchmark score --gt GT.npy --pred PRED.npy [--objects OBJ.npy]
//                       [--fvmd-accel reference|second-difference] --json OUT.json [--threads N]
// scores arrays of forecasts (METRICS.md). The forecaster runner is a later addition.
// Exit codes: 0 success, 2 bad input or usage (message on stderr), 1 internal error.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "benchmarks/score_arrays.h"
#include "core/error.h"

namespace {

constexpr const char* kName = "run-benchmark";

int Fail(int code, const std::string& message) {
  std::cerr << kName << ": error: " << message << "\n";
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"futuretracks benchmark: score track forecasts against true futures", kName};
  app.require_subcommand(0, 1);

  // score: flags straight into the config struct
  ft::benchmarks::ScoreConfig config;
  std::string gt, pred, objects, json;
  CLI::App* score = app.add_subcommand(
      "score",
      "Score predicted track grids against ground-truth futures (.npy arrays) and "
      "write the metrics as JSON");
  score->add_option("--gt", gt, "ground-truth futures, float32 [S, K, T, Gy, Gx, 2]")->required();
  score->add_option("--pred", pred, "predicted samples, float32 [S, K, T, Gy, Gx, 2]")->required();
  score->add_option("--objects", objects, "frame-0 object ids, integer [S, Gy, Gx]; enables lrtl");
  score
      ->add_option("--fvmd-accel", config.fvmd_accel,
                   "FVMD acceleration: reference (the public code) or second-difference "
                   "(the paper's text)")
      ->capture_default_str();
  score->add_option("--json", json, "output report (written atomically)")->required();
  score->add_option("--threads", config.threads, "worker threads, 0 = all cores")
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return Fail(2, std::string(e.what()) + " (see --help)");
  }

  if (!*score) {
    return Fail(2,
                "the benchmark runner is not built yet; only 'run-benchmark score' is "
                "available (see run-benchmark score --help)");
  }

  try {
    config.gt = gt;
    config.pred = pred;
    config.objects = objects;
    config.json = json;
    ft::benchmarks::RunScore(config);
  } catch (const ft::InputError& e) {
    return Fail(2, e.what());
  } catch (const ft::IoError& e) {
    return Fail(2, e.what());
  } catch (const std::exception& e) {
    return Fail(1, std::string("internal: ") + e.what());
  }
  return 0;
}
