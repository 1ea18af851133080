#pragma once
// The training recipe of the track model (docs/forecaster.md): data, output, the stages to
// run and each stage's settings, the architecture, and the JSON form recorded in every
// checkpoint and read from `train-forecaster --config`. Torch-free.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "model/model_config.h"

namespace ft::model {

// Hyper-parameters of one training stage.
struct StageConfig {
  int steps = 1000;
  int batch_size = 16;
  double lr = 1e-3;        // peak AdamW learning rate
  int warmup_steps = 100;  // linear warm-up, then cosine decay to lr_final_fraction * lr
  double lr_final_fraction = 0.1;
  // Exponential moving average of the weights: 0 = off; d in (0, 1): after each step the
  // average moves by (1 - d') towards the weights, d' = min(d, (1 + step) / (10 + step)), and
  // the inference checkpoint holds the average (the resumable state keeps both).
  double ema_decay = 0;
  // Horizontal flip augmentation: each drawn row is mirrored with probability 1/2 (its images
  // and tracks together, x -> W - x with the query grid's columns reversed).
  bool flip = false;
};

// The names of the training stages in the order of a full run (model/train_stages.h):
// vae, forecaster, regression, raw-flow.
std::vector<std::string> TrainStageNames();

struct TrainConfig {
  std::filesystem::path data;  // dataset root
  std::string split = "train";
  std::filesystem::path out;  // output folder
  // stages, in order (the forecaster stage needs the vae stage's VAE)
  std::vector<std::string> stages = TrainStageNames();
  int threads = 2;  // LibTorch intra-op threads (0: its default)
  std::uint64_t seed = 0;
  int max_scenes = 0;  // 0: the whole split
  std::string device = "cpu";
  ModelConfig model;  // architecture (variant is set per stage)
  // each stage's settings (JSON keys "vae", "forecaster", "regression", "raw_flow")
  StageConfig vae{3000, 16, 1e-3, 100, 0.1};
  StageConfig latent_flow{3000, 16, 1e-3, 100, 0.1};
  StageConfig regression{1000, 16, 1e-3, 100, 0.1};
  StageConfig raw_flow{2000, 16, 1e-3, 100, 0.1};
  double beta = 1e-6;           // KL weight of the VAE
  double huber_delta_px = 1.0;  // Huber threshold of the VAE reconstruction, pixels
  double weight_decay = 0.01;
  double clip_grad_norm = 1.0;
  int stats_scenes = 512;      // scenes used to measure the latent mean / std
  int checkpoint_every = 250;  // steps between resumable checkpoints
  int log_every = 25;          // steps between log lines
  bool resume = true;          // continue from <out>/state if present
  int stop_after_steps = 0;    // stop (checkpointed) after this many steps of this
                               // run, to be resumed later; 0: run to the end
  std::string command;         // the command line, recorded in checkpoints
};

// The resolved config as JSON (recorded in every checkpoint and in the state folder).
OrderedJson ToJson(const TrainConfig& config);
// Reads a JSON training config (strict; unknown keys are an error) over `config`. The "model"
// object is the architecture of every variant (a "variant" in it is ignored).
void ReadTrainConfigJson(const Json& json, const std::string& where, TrainConfig* config);

// Checks what can be checked before any data is read: known stage names, an output folder,
// every stage's settings, the losses' and optimiser's settings, stats_scenes, the checkpoint
// and log intervals. ft::InputError naming the field.
void ValidateTrainConfig(const TrainConfig& config);

}  // namespace ft::model
