#pragma once
// Training of the forecaster and its variants (SPEC section 7): the trajectory VAE, then the
// latent denoiser, and the regression / raw-flow variants from the same code. Torch-free
// interface, used by tools/train_forecaster.cc.
//
// Output folder:
//   <out>/forecaster, <out>/regression, <out>/raw-flow   inference checkpoints (Forecaster::Load)
//   <out>/state/<stage>/                                  resumable state: weights, optimiser, step
//   <out>/train.log                                       one line per logged step
// Every random choice (initialisation, batches, noise, t) derives from (seed, stage, step),
// so a run resumed from its last checkpoint continues exactly as an uninterrupted one.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "model/model_config.h"

namespace ft::model {

// Hyper-parameters of one training stage.
struct StageConfig {
  int steps = 1000;
  int batch_size = 16;
  double lr = 1e-3;          // peak AdamW learning rate
  int warmup_steps = 100;    // linear warm-up, then cosine decay to lr_final_fraction * lr
  double lr_final_fraction = 0.1;
};

struct TrainConfig {
  std::filesystem::path data;          // dataset root
  std::string split = "train";
  std::filesystem::path out;           // output folder
  // stages, in order: vae, forecaster (needs vae), regression, raw-flow
  std::vector<std::string> stages = {"vae", "forecaster", "regression", "raw-flow"};
  int threads = 2;                     // LibTorch intra-op threads (0: its default)
  std::uint64_t seed = 0;
  int max_scenes = 0;                  // 0: the whole split
  std::string device = "cpu";
  ModelConfig model;                   // architecture (variant is set per stage)
  StageConfig vae{3000, 16, 1e-3, 100, 0.1};
  StageConfig forecaster{3000, 16, 1e-3, 100, 0.1};
  StageConfig regression{1000, 16, 1e-3, 100, 0.1};
  StageConfig raw_flow{2000, 16, 1e-3, 100, 0.1};
  double beta = 1e-6;                  // KL weight of the VAE
  double huber_delta_px = 1.0;         // Huber threshold of the VAE reconstruction, pixels
  double weight_decay = 0.01;
  double clip_grad_norm = 1.0;
  int stats_scenes = 512;              // scenes used to measure the latent mean / std
  int checkpoint_every = 250;          // steps between resumable checkpoints
  int log_every = 25;                  // steps between log lines
  bool resume = true;                  // continue from <out>/state if present
  int stop_after_steps = 0;            // stop (checkpointed) after this many steps of this
                                       // run, to be resumed later; 0: run to the end
  std::string command;                 // the command line, recorded in checkpoints
};

// The resolved config as JSON (recorded in every checkpoint and in the state folder).
OrderedJson ToJson(const TrainConfig& config);
// Reads a JSON training config (strict; unknown keys are an error) over `config`.
void ReadTrainConfigJson(const Json& json, const std::string& where, TrainConfig* config);

struct StageResult {
  std::string stage;
  int steps = 0;
  double final_loss = 0;   // mean loss over the last log_every steps
  double first_loss = 0;   // mean loss over the first log_every steps
  double seconds = 0;      // wall time spent in this stage (this and earlier runs)
  bool complete = false;   // false: stopped by stop_after_steps (resume to finish)
};

// Runs the stages. Throws ft::InputError (bad config, empty/mismatched split, a state folder
// made with another config) and ft::IoError. `log` receives every log line (may be empty).
std::vector<StageResult> Train(const TrainConfig& config,
                               const std::function<void(const std::string&)>& log = {});

}  // namespace ft::model
