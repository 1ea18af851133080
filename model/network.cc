#include "model/network.h"

#include <sstream>
#include <system_error>

#include "core/atomic_file.h"
#include "core/checksum.h"
#include "core/error.h"
#include "dataset/checkpoint_layout.h"
#include "dataset/data_identity.h"

namespace ft::model {

namespace fs = std::filesystem;

TrackNetImpl::TrackNetImpl(const ModelConfig& config, const fs::path& script_dir)
    : config_(config) {
  Validate(config_, "model::TrackNet");
  if (config_.variant == Variant::kLatentFlow)
    vae = register_module("vae", TrajectoryVae(config_, script_dir));
  denoiser = register_module("denoiser", Denoiser(config_, script_dir));
  const int d = config_.latent_channels;
  latent_mean_ = register_buffer("latent_mean", torch::zeros({d}));
  latent_std_ = register_buffer("latent_std", torch::ones({d}));
  if (!config_.latent_mean.empty())
    SetStatistics(config_.displacement_scale, config_.latent_mean, config_.latent_std);
}

void TrackNetImpl::SetStatistics(double displacement_scale, std::vector<double> mean,
                                 std::vector<double> std) {
  FT_CHECK(displacement_scale > 0);
  config_.displacement_scale = displacement_scale;
  if (!mean.empty()) {
    FT_CHECK(mean.size() == static_cast<std::size_t>(config_.latent_channels));
    FT_CHECK(std.size() == mean.size());
    torch::NoGradGuard no_grad;
    latent_mean_.copy_(torch::tensor(mean, torch::kFloat64).to(torch::kFloat32));
    latent_std_.copy_(torch::tensor(std, torch::kFloat64).to(torch::kFloat32));
    config_.latent_mean = std::move(mean);
    config_.latent_std = std::move(std);
  }
}

torch::Tensor QueryGrid(const ModelConfig& config, torch::Device device) {
  const int g = config.grid;
  const ft::QueryGrid q = config.Grid();
  torch::Tensor i = torch::arange(g, torch::kFloat32);
  torch::Tensor px = (q.X(0) + q.CellX() * i) * (2.0 / config.resolution) - 1.0;
  // point [iy, ix] = (x_ix, y_iy)
  torch::Tensor x = px.view({1, g}).expand({g, g});
  torch::Tensor y = px.view({g, 1}).expand({g, g});
  return torch::stack({x, y}, -1).to(device);
}

torch::Tensor TrackNetImpl::TracksToTokens(const torch::Tensor& u, const torch::Tensor& images,
                                           const torch::Tensor& noise) {
  const torch::Tensor grid = QueryGrid(config_, u.device());
  if (config_.variant != Variant::kLatentFlow)
    return PatchifyGrid((u - grid) / config_.displacement_scale, config_.patch);
  auto ctx = vae->ImageContext(images, /*for_decoding=*/false);
  auto [mean, logvar] = vae->Encode(u, grid, ctx);
  torch::Tensor z = noise.defined() ? mean + torch::exp(0.5 * logvar) * noise : mean;
  return (z - latent_mean_.to(z.device())) / latent_std_.to(z.device());
}

torch::Tensor TrackNetImpl::TokensToTracks(const torch::Tensor& tokens,
                                           const TrajectoryVaeImpl::Context* vae_ctx,
                                           const torch::Tensor& gate) {
  const torch::Tensor grid = QueryGrid(config_, tokens.device());
  if (config_.variant != Variant::kLatentFlow) {
    torch::Tensor delta = UnpatchifyGrid(tokens, config_.patch, config_.grid, 2);
    if (gate.defined()) delta = delta * gate;
    return grid + delta * config_.displacement_scale;
  }
  FT_CHECK(vae_ctx != nullptr);
  torch::Tensor z = tokens * latent_std_.to(tokens.device()) + latent_mean_.to(tokens.device());
  return vae->Decode(z, grid, *vae_ctx, gate);
}

torch::Tensor TrackNetImpl::MotionGate(const torch::Tensor& images) {
  torch::Tensor logits = denoiser->MotionLogits(images, QueryGrid(config_, images.device()));
  return logits.defined() ? GateFromLogits(logits, config_.motion_gate_threshold) : logits;
}

torch::Tensor TrackNetImpl::Sample(const torch::Tensor& images, const torch::Tensor& noise) {
  FT_CHECK(images.size(0) == 1);
  const int64_t k = noise.size(0);
  const auto opts = noise.options();
  const std::vector<ImageKv> kv = denoiser->ImageContext(images);
  torch::Tensor x;
  if (config_.variant == Variant::kRegression) {
    // deterministic: one prediction from x = 0, t = 0, repeated K times
    torch::Tensor zero = torch::zeros({1, noise.size(1), noise.size(2), noise.size(3)}, opts);
    x = denoiser->forward(zero, torch::zeros({1}, opts), kv).expand({k, -1, -1, -1});
  } else {
    // the learnt velocity from t = 0 (noise) to t = 1 (data)
    const auto velocity = [&](const torch::Tensor& at, double t) {
      return denoiser->forward(at, torch::full({k}, t, opts), kv);
    };
    x = IntegrateVelocity(velocity, noise * config_.noise_scale, config_.sampling_steps,
                          config_.sampler == "heun");
  }
  const torch::Tensor gate = MotionGate(images);
  if (config_.variant != Variant::kLatentFlow) return TokensToTracks(x, nullptr, gate);
  const auto ctx = vae->ImageContext(images);
  return TokensToTracks(x, &ctx, gate);
}

torch::Tensor IntegrateVelocity(
    const std::function<torch::Tensor(const torch::Tensor&, double)>& velocity, torch::Tensor x,
    int steps, bool heun) {
  const double dt = 1.0 / steps;
  for (int i = 0; i < steps; ++i) {
    const torch::Tensor v = velocity(x, i * dt);
    if (!heun || i + 1 == steps) {
      x = x + dt * v;
      continue;
    }
    // Heun: the velocity at the Euler step's end averaged in (not on the last step, whose end
    // is the data)
    x = x + 0.5 * dt * (v + velocity(x + dt * v, (i + 1) * dt));
  }
  return x;
}

std::int64_t CountParameters(const torch::nn::Module& module) {
  std::int64_t n = 0;
  for (const auto& p : module.parameters()) n += p.numel();
  return n;
}

void SaveModule(torch::nn::Module& module, const fs::path& path) {
  torch::serialize::OutputArchive archive;
  module.save(archive);
  WriteFileAtomic(path,
                  SerializeArchive(archive, "model::SaveModule(): cannot write " + path.string()));
}

std::string SerializeArchive(torch::serialize::OutputArchive& archive, const std::string& what) {
  // to memory: an archive saved to a file records the file's name, so the bytes would depend
  // on the temporary name it is written under
  std::ostringstream bytes;
  try {
    archive.save_to(bytes);
  } catch (const c10::Error& e) {
    throw IoError(what + ": " + e.what_without_backtrace());
  }
  return std::move(bytes).str();
}

void LoadModule(torch::nn::Module& module, const fs::path& path) {
  // remember every tensor's shape: InputArchive replaces tensors wholesale
  std::vector<std::pair<std::string, std::vector<int64_t>>> shapes;
  for (const auto& p : module.named_parameters())
    shapes.emplace_back(p.key(), p.value().sizes().vec());
  for (const auto& b : module.named_buffers())
    shapes.emplace_back(b.key(), b.value().sizes().vec());
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path.string());
    module.load(archive);
  } catch (const c10::Error& e) {
    throw InputError(
        "model::LoadModule(): " + path.string() +
        " is not a readable weights file for this network: " + e.what_without_backtrace());
  }
  std::size_t i = 0;
  auto check = [&](const std::string& key, const torch::Tensor& t) {
    if (i >= shapes.size() || shapes[i].first != key || shapes[i].second != t.sizes().vec())
      throw InputError("model::LoadModule(): " + path.string() + ": tensor '" + key +
                       "' has another shape than the configured network expects");
    ++i;
  };
  for (const auto& p : module.named_parameters()) check(p.key(), p.value());
  for (const auto& b : module.named_buffers()) check(b.key(), b.value());
}

void SaveCheckpoint(const fs::path& dir, TrackNet& net, const OrderedJson& training) {
  std::error_code ec;
  if (!dir.parent_path().empty()) fs::create_directories(dir.parent_path(), ec);
  const fs::path staged = TemporarySibling(dir);
  fs::create_directories(staged, ec);
  if (ec) throw IoError("model::SaveCheckpoint(): cannot create " + staged.string());
  SaveModule(*net, dataset::CheckpointWeightsFile(staged));
  const ModelConfig& c = net->config();
  if (!c.torchscript_encoder.empty())
    throw InputError("model::SaveCheckpoint(): copy the TorchScript encoder " +
                     c.torchscript_encoder + " into the checkpoint folder yourself");
  OrderedJson j;
  j["format"] = dataset::kCheckpointFormat;
  j["format_version"] = dataset::kCheckpointFormatVersion;
  j["model"] = ToJson(c);
  j["weights"] = {{"file", dataset::kCheckpointWeights},
                  {"sha256", Sha256File(dataset::CheckpointWeightsFile(staged))},
                  {"parameters", CountParameters(*net)}};
  j["training"] = training;
  WriteJsonFile(dataset::CheckpointConfigFile(staged), j);
  CommitDirectory(staged, dir);
}

TrackNet LoadCheckpoint(const fs::path& dir, OrderedJson* training) {
  const std::string where = "model::LoadCheckpoint(" + dir.string() + ")";
  const fs::path cfg_path = dataset::CheckpointConfigFile(dir);
  Json j;
  try {
    j = dataset::ReadCheckpointConfig(dir);
  } catch (const Error& e) {
    throw InputError(where + ": " + e.what());
  }
  if (!j.contains("model") || !j.contains("weights") || !j["weights"].is_object())
    throw InputError(where + ": config.json lacks 'model' or 'weights'");
  const ModelConfig config = ModelConfigFromJson(j["model"], cfg_path.string() + ": model");
  const fs::path weights = dir / j["weights"].value("file", dataset::kCheckpointWeights);
  if (!fs::is_regular_file(weights)) throw InputError(where + ": missing " + weights.string());
  const std::string expected = j["weights"].value("sha256", "");
  if (Sha256File(weights) != expected)
    throw InputError(where + ": " + weights.string() +
                     " is corrupted (its sha256 differs from the one in config.json)");
  TrackNet net(config, dir);
  LoadModule(*net, weights);
  if (training)
    *training = j.contains("training") ? OrderedJson(j["training"]) : OrderedJson::object();
  net->eval();
  return net;
}

}  // namespace ft::model
