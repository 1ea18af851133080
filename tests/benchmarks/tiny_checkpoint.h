#pragma once
// Shared by the tests of the LibTorch methods in the benchmark: splits made with the real
// generate-dataset at the size of the tiny model of tests/model/tiny_model.h (32 px, an 8 x 8
// grid, T = 16: the fewest frames FVMD scores), and a tiny forecaster trained on one with the
// real train-forecaster in about a second.
#include <filesystem>
#include <string>

#include "core/atomic_file.h"
#include "core/json_io.h"
#include "tests/benchmarks/benchmark_test_data.h"
#include "tests/model/tiny_model.h"

namespace ft::benchmarks::testing {

inline constexpr int kTinyFrames = 16;

// Generates split `split` of `scenes` x `futures` into `root`, keeping frames `frames`
// (all | first | none). Returns "" on success, else the tool's output.
inline std::string MakeTinySplit(const std::filesystem::path& root, const std::string& split,
                                 const std::string& frames, int scenes, int futures) {
  const ToolResult r =
      RunTool("generate-dataset",
              "--split " + split + " --frames " + frames + " --scenes " + std::to_string(scenes) +
                  " --futures " + std::to_string(futures) +
                  " --engine bullet --seed 5 --resolution 32 --grid 8 "
                  "--frames-per-future " +
                  std::to_string(kTinyFrames) + " --threads 2 --out '" + root.string() + "'");
  return r.code == 0 ? "" : r.output;
}

// Trains the tiny forecaster conditioned on `cond_frames` frames (1, or 2 on a split kept with
// --frames all) on split `split` of `data`, a few steps per stage, into `out`; the checkpoint is
// <out>/forecaster. Its motion gate lets every point move at sampling, so that samples depend
// on the frames. `extra_flags` go to train-forecaster as they are. Returns "" on success, else
// the tool's output.
inline std::string TrainTinyForecaster(const std::filesystem::path& data, const std::string& split,
                                       int cond_frames, const std::filesystem::path& out,
                                       const std::string& extra_flags = "") {
  model::ModelConfig c = model::testing::TinyConfig();
  c.frames = kTinyFrames;
  OrderedJson m = model::ToJson(c);
  for (const char* k : {"variant", "displacement_scale", "latent_mean", "latent_std"}) m.erase(k);
  const OrderedJson stage = {{"steps", 4}, {"batch_size", 2}, {"warmup_steps", 1}};
  const OrderedJson recipe = {{"model", m},
                              {"vae", stage},
                              {"forecaster", stage},
                              {"checkpoint_every", 4},
                              {"log_every", 2}};
  std::filesystem::create_directories(out);
  const std::filesystem::path path = out / "recipe.json";
  WriteFileAtomic(path, recipe.dump(2) + "\n");
  const ToolResult r =
      RunTool("train-forecaster",
              "--data '" + data.string() + "' --split " + split + " --out '" + out.string() +
                  "' --config '" + path.string() +
                  "' --stages vae,forecaster --threads 1 --seed 3 --cond-frames " +
                  std::to_string(cond_frames) + " --motion-gate-threshold 0.001 " + extra_flags);
  return r.code == 0 ? "" : r.output;
}

}  // namespace ft::benchmarks::testing
