#pragma once
// The whole track model as one LibTorch module (internal to ft::model): the trajectory VAE
// (latent-flow variant only) and the denoiser, the mapping between tracks and generated tokens,
// the Euler sampler, and the checkpoint format (docs/forecaster.md).
//
// Checkpoint folder: config.json {"format": "futuretracks-forecaster", "format_version": 1,
// "model": ModelConfig, "weights": {"file", "sha256", "parameters"}, "training": {...}} and
// weights.pt (torch::save of this module).
#include <torch/torch.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "core/json_io.h"
#include "model/denoiser.h"
#include "model/model_config.h"
#include "model/trajectory_vae.h"

namespace ft::model {

// The normalised query grid [G, G, 2] (x, y) of `config` on `device` (config.Grid(),
// u = 2 x / resolution - 1).
torch::Tensor QueryGrid(const ModelConfig& config, torch::Device device);

// Integrates dx/dt = velocity(x, t) from t = 0 to t = 1 in `steps` equal steps: Euler, or with
// `heun` Heun's method on every step but the last (ModelConfig::sampler).
torch::Tensor IntegrateVelocity(
    const std::function<torch::Tensor(const torch::Tensor&, double)>& velocity, torch::Tensor x,
    int steps, bool heun);

class TrackNetImpl : public torch::nn::Module {
 public:
  // `script_dir`: folder of a TorchScript image encoder named in the config (if any).
  TrackNetImpl(const ModelConfig& config, const std::filesystem::path& script_dir);

  const ModelConfig& config() const { return config_; }
  // Sets the statistics measured on the training data (latent mean/std: latent flow only).
  void SetStatistics(double displacement_scale, std::vector<double> latent_mean,
                     std::vector<double> latent_std);

  // Generated tokens [N, T, S, C] of normalised tracks u [N, T, G, G, 2]: patchified
  // displacements / displacement_scale (raw flow, regression) or standardised VAE latents
  // sampled from the posterior with `noise` (latent flow; `noise` may be undefined: the mean).
  torch::Tensor TracksToTokens(const torch::Tensor& u, const torch::Tensor& images,
                               const torch::Tensor& noise);
  // The inverse mapping; vae_ctx from vae->ImageContext (latent flow only). A defined `gate`
  // (MotionGate) multiplies the displacements.
  torch::Tensor TokensToTracks(const torch::Tensor& tokens,
                               const TrajectoryVaeImpl::Context* vae_ctx,
                               const torch::Tensor& gate = torch::Tensor());
  // The motion mask's gate [B, 1, G, G, 1] (exactly 0 or 1) for images [B, F, 3, S, S];
  // undefined without a motion mask.
  torch::Tensor MotionGate(const torch::Tensor& images);

  // K samples for one scene, images [1, F, 3, S, S]; noise [K, T, S, C] is the t = 0 state.
  // Returns normalised tracks [K, T, G, G, 2]. Image keys/values are computed once.
  torch::Tensor Sample(const torch::Tensor& images, const torch::Tensor& noise);

  TrajectoryVae vae{nullptr};  // latent flow only
  Denoiser denoiser{nullptr};

 private:
  ModelConfig config_;
  torch::Tensor latent_mean_, latent_std_;  // buffers [C] (latent flow)
};
TORCH_MODULE(TrackNet);

// Number of parameters of a module.
std::int64_t CountParameters(const torch::nn::Module& module);

// Writes a checkpoint folder atomically (staged next to `dir`, then renamed into place).
// `training` is recorded as is (command, data, losses, ...).
void SaveCheckpoint(const std::filesystem::path& dir, TrackNet& net, const OrderedJson& training);

// Reads a checkpoint folder. Throws ft::InputError naming the folder when config.json is
// missing or malformed, the format is unknown, weights.pt does not match its recorded
// checksum, or its tensors do not fit the configured network.
TrackNet LoadCheckpoint(const std::filesystem::path& dir, OrderedJson* training = nullptr);

// Saves / loads the parameters and buffers of any module to one file (atomic write);
// ft::InputError naming `path` if the file is unreadable or does not fit the module.
// The file records no temporary name.
void SaveModule(torch::nn::Module& module, const std::filesystem::path& path);
void LoadModule(torch::nn::Module& module, const std::filesystem::path& path);
// The bytes of `archive` as a file holds them (for WriteFileAtomic); ft::IoError starting with
// `what` when LibTorch cannot serialise it.
std::string SerializeArchive(torch::serialize::OutputArchive& archive, const std::string& what);

}  // namespace ft::model
