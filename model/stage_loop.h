#pragma once
// The step loop every training stage runs (internal to ft::model, LibTorch API): AdamW with
// warm-up and cosine decay, gradient clipping, log lines, resumable checkpoints in
// <out>/state/<stage>/, and what the stages of one run share (StageContext).
#include <torch/torch.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "model/train_data.h"
#include "model/trainer.h"

namespace ft::model {

// Writes each line to the log file and to the caller's sink.
class Logger {
 public:
  Logger(const std::filesystem::path& file, std::function<void(const std::string&)> sink);
  void operator()(const std::string& line);

 private:
  std::ofstream out_;
  std::function<void(const std::string&)> sink_;
};

// What the stages of one Train() call share.
struct StageContext {
  const TrainConfig& config;  // resolved: model.displacement_scale is measured on the data
  const TrainData& data;
  torch::Device device;
  Logger& log;
  // The training record written into every checkpoint (command, data, config, and the VAE's
  // figures once known).
  OrderedJson record;
  // The VAE's latent statistics per channel: measured by stage "vae", or read from its state
  // folder by LoadVaeStatistics.
  std::vector<double> latent_mean, latent_std;
};

// One stage as RunStage runs it.
struct StageRun {
  std::string name;
  StageConfig stage;
  std::vector<torch::Tensor> params;  // trained parameters
  torch::nn::Module* state_module;    // saved for resuming
  // loss of one step; `seed` derives every random choice of the step
  std::function<torch::Tensor(int step, std::uint64_t seed)> loss;
  std::function<void(const StageResult&)> save;  // writes the inference checkpoint
};

// Runs (or resumes, when config.resume and <out>/state/<name>/state.json exist) the steps of
// `run`. The state of a resumed stage must have been made with the same `identity`
// (StageIdentity), else ft::InputError. With run.stage.ema_decay > 0, run.save sees the
// parameters replaced by their moving average, and on return they hold the average.
StageResult RunStage(const TrainConfig& config, const StageRun& run, const OrderedJson& identity,
                     Logger& log);

// <out>/state/<stage>.
std::filesystem::path StateDir(const TrainConfig& config, const std::string& stage);
// Creates `dir` and its parents; ft::IoError naming it when that fails.
void MakeDirectories(const std::filesystem::path& dir);

// A stage's figures as recorded in checkpoints: stage, steps, first and final loss, seconds.
OrderedJson ToJson(const StageResult& result);

// Standard normal noise of `shape` drawn from `seed` alone, on `device`.
torch::Tensor Randn(at::IntArrayRef shape, std::uint64_t seed, torch::Device device);

// The VAE of stage "vae" as the latent denoiser reads it (model/vae_stage.cc): its weights,
// and its latent statistics, which LoadVaeStatistics puts into `context` (with the VAE's
// figures into context.record) when the VAE was trained by an earlier run. ft::InputError
// naming `stage` when there is no trained VAE.
std::filesystem::path VaeWeightsFile(const TrainConfig& config);
void LoadVaeStatistics(StageContext& context, const std::string& stage);

}  // namespace ft::model
