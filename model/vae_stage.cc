// Stage "vae": the trajectory VAE, trained to reconstruct the training futures, then its
// latent statistics (per channel, over frames and cells, of posterior means), which
// standardise the latent denoiser's targets.
#include <sstream>

#include "core/error.h"
#include "model/motion_mask.h"
#include "model/network.h"
#include "model/stage_loop.h"
#include "model/train_stages.h"

namespace ft::model {

namespace fs = std::filesystem;

namespace {

constexpr char kVaeWeights[] = "vae.pt";
constexpr char kLatentStats[] = "latent_stats.json";

// Posterior means of the first stats_scenes training rows: the latent statistics into
// `context`, the reconstruction error into the log and the training record.
void MeasureLatents(TrajectoryVaeImpl& vae, const torch::Tensor& qgrid, StageContext& context) {
  const TrainConfig& cfg = context.config;
  const TrainData& data = context.data;
  const torch::Device device = context.device;
  const bool gated = cfg.model.motion_mask_width > 0;
  const double px_per_unit = cfg.model.resolution / 2.0;
  torch::NoGradGuard no_grad;
  vae.eval();
  const int64_t n = std::min<int64_t>(cfg.stats_scenes, data.Rows());
  torch::Tensor sum = torch::zeros({cfg.model.latent_channels}, torch::kFloat64);
  torch::Tensor sq = torch::zeros_like(sum);
  int64_t count = 0;
  double mae = 0, moving_err = 0, moving_count = 0;
  for (int64_t i = 0; i < n; i += 32) {
    const int64_t m = std::min<int64_t>(32, n - i);
    torch::Tensor u = data.tracks.narrow(0, i, m).to(device);
    torch::Tensor im = RowImages(data, RowRange(i, m), device);
    auto ctx = vae.ImageContext(im);
    torch::Tensor mean = vae.Encode(u, qgrid, ctx).first;
    torch::Tensor moving = MovingPoints(u);
    torch::Tensor err =
        (vae.Decode(mean, qgrid, ctx, gated ? moving.unsqueeze(1).unsqueeze(-1) : torch::Tensor()) -
         u)
            .abs() *
        px_per_unit;  // [m, T, G, G, 2]
    mae += err.mean().item<double>() * m;
    moving_err += (err * moving.unsqueeze(1).unsqueeze(-1)).sum().item<double>();
    moving_count += moving.sum().item<double>() * err.size(1) * 2;
    torch::Tensor flat = mean.reshape({-1, mean.size(-1)}).to(torch::kCPU).to(torch::kFloat64);
    sum += flat.sum(0);
    sq += flat.pow(2).sum(0);
    count += flat.size(0);
  }
  torch::Tensor mu = sum / count;
  torch::Tensor sd = (sq / count - mu.pow(2)).clamp_min(1e-12).sqrt().clamp_min(1e-4);
  context.latent_mean.assign(mu.data_ptr<double>(), mu.data_ptr<double>() + mu.numel());
  context.latent_std.assign(sd.data_ptr<double>(), sd.data_ptr<double>() + sd.numel());
  std::ostringstream os;
  os << "[vae] reconstruction mean abs error (posterior mean) on " << n
     << " training futures: " << mae / n
     << " px (moving points: " << moving_err / std::max(1.0, moving_count) << " px); latent std:";
  for (double s : context.latent_std) os << " " << s;
  context.log(os.str());
  context.record["vae"]["recon_mae_px"] = mae / n;
  context.record["vae"]["recon_mae_moving_px"] = moving_err / std::max(1.0, moving_count);
}

}  // namespace

fs::path VaeWeightsFile(const TrainConfig& config) {
  return StateDir(config, kVaeStage) / kVaeWeights;
}

StageResult TrainVaeStage(const TrainStage& stage, StageContext& context) {
  const TrainConfig& cfg = context.config;
  const StageConfig& settings = cfg.*stage.settings;
  const torch::Device device = context.device;
  TrajectoryVae vae(cfg.model, fs::path());
  vae->to(device);
  vae->train();
  const torch::Tensor qgrid = QueryGrid(cfg.model, device);
  const bool gated = cfg.model.motion_mask_width > 0;
  const double px_per_unit = cfg.model.resolution / 2.0;
  StageRun run;
  run.name = stage.name;
  run.stage = settings;
  run.params = vae->parameters();
  run.state_module = vae.get();
  run.loss = [&](int, std::uint64_t seed) {
    Batch b = MakeBatch(context.data, settings.batch_size, seed, device, settings.flip);
    auto ctx = vae->ImageContext(b.images);
    auto [mean, logvar] = vae->Encode(b.u, qgrid, ctx);
    torch::Tensor z = mean + torch::exp(0.5 * logvar) * Randn(mean.sizes(), seed ^ 1, device);
    // with a motion mask the decoder only has to produce the moving points' motion: the
    // static points are gated by the truth here, by the mask's prediction when sampling
    torch::Tensor gate;
    if (gated) gate = MovingPoints(b.u).unsqueeze(1).unsqueeze(-1);
    torch::Tensor rec = vae->Decode(z, qgrid, ctx, gate);
    torch::Tensor rec_loss = torch::huber_loss((rec - b.u) * px_per_unit, torch::zeros_like(rec),
                                               at::Reduction::Mean, cfg.huber_delta_px);
    torch::Tensor kl = 0.5 * (mean.pow(2) + torch::exp(logvar) - 1 - logvar).mean();
    return rec_loss + cfg.beta * kl;
  };
  const StageResult result = RunStage(cfg, run, StageIdentity(cfg, stage), context.log);
  if (!result.complete) return result;

  context.record["vae"] = ToJson(result);
  MeasureLatents(*vae, qgrid, context);
  SaveModule(*vae, VaeWeightsFile(cfg));
  OrderedJson stats;
  stats["mean"] = context.latent_mean;
  stats["std"] = context.latent_std;
  stats["vae"] = context.record["vae"];
  WriteJsonFile(StateDir(cfg, stage.name) / kLatentStats, stats);
  return result;
}

void LoadVaeStatistics(StageContext& context, const std::string& stage) {
  if (!context.latent_mean.empty()) return;  // measured by stage "vae" of this run
  const fs::path dir = StateDir(context.config, kVaeStage);
  const fs::path stats = dir / kLatentStats;
  if (!fs::is_regular_file(stats) || !fs::is_regular_file(dir / kVaeWeights))
    throw InputError("stage '" + stage + "' needs a trained VAE in " + dir.string() +
                     " (run stage '" + kVaeStage + "' first)");
  const Json j = ReadJsonFile(stats);
  context.latent_mean = j.at("mean").get<std::vector<double>>();
  context.latent_std = j.at("std").get<std::vector<double>>();
  if (j.contains("vae")) context.record["vae"] = OrderedJson(j["vae"]);
}

}  // namespace ft::model
