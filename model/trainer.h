#pragma once
// Training of the track model and its variants (docs/forecaster.md): the trajectory VAE, then
// the latent denoiser, and the regression / raw-flow variants from the same code. Torch-free
// interface, used by tools/train_forecaster.cc.
//
// Output folder:
//   <out>/forecaster, <out>/regression, <out>/raw-flow   inference checkpoints (TrackModel::Load)
//   <out>/state/<stage>/                                  resumable state: weights, optimiser, step
//   <out>/train.log                                       one line per logged step
// Every random choice (initialisation, batches, noise, t) derives from (seed, stage, step),
// so a run resumed from its last checkpoint continues exactly as an uninterrupted one.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "model/train_config.h"

namespace ft::model {

struct StageResult {
  std::string stage;
  int steps = 0;
  double final_loss = 0;  // mean loss over the last log_every steps
  double first_loss = 0;  // mean loss over the first log_every steps
  double seconds = 0;     // wall time spent in this stage (this and earlier runs)
  bool complete = false;  // false: stopped by stop_after_steps (resume to finish)
};

// Runs the stages. Throws ft::InputError (bad config, empty/mismatched split, a state folder
// made with another config) and ft::IoError. `log` receives every log line (may be empty).
std::vector<StageResult> Train(const TrainConfig& config,
                               const std::function<void(const std::string&)>& log = {});

// <out>/state/<stage>: the folder a stage's resumable state lives in, and the part of <out> a
// run of that stage locks against a second writer (tools/train_forecaster.cc).
std::filesystem::path StageStateDir(const std::filesystem::path& out, const std::string& stage);

}  // namespace ft::model
