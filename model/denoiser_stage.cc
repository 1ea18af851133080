// The denoiser stages: "forecaster" (flow matching of the VAE's standardised latents),
// "raw-flow" (flow matching of patchified raw displacements) and "regression" (one
// deterministic prediction trained with MSE). In every variant the motion mask is trained
// next to the denoiser. Each writes the inference checkpoint <out>/<variant name>.
#include <sstream>

#include "model/motion_mask.h"
#include "model/network.h"
#include "model/stage_loop.h"
#include "model/train_stages.h"

namespace ft::model {

namespace fs = std::filesystem;

namespace {

// The denoiser's objective for targets x1 [N, T, S, C] given the image keys/values;
// `seed` derives its noise.
using Objective = torch::Tensor (*)(DenoiserImpl& denoiser, const torch::Tensor& x1,
                                    const std::vector<ImageKv>& kv, std::uint64_t seed,
                                    torch::Device device);

// Rectified flow: x_t = (1 - t) x0 + t x1, target velocity x1 - x0, t logit-normal.
torch::Tensor FlowObjective(DenoiserImpl& denoiser, const torch::Tensor& x1,
                            const std::vector<ImageKv>& kv, std::uint64_t seed,
                            torch::Device device) {
  const int64_t n = x1.size(0);
  torch::Tensor x0 = Randn(x1.sizes(), seed ^ 2, device);
  torch::Tensor t = torch::sigmoid(Randn({n}, seed ^ 3, device));
  torch::Tensor tb = t.view({n, 1, 1, 1});
  torch::Tensor xt = (1 - tb) * x0 + tb * x1;
  return torch::mse_loss(denoiser.forward(xt, t, kv), x1 - x0);
}

// Regression: the prediction from x = 0, t = 0, with MSE to the observed future.
torch::Tensor RegressionObjective(DenoiserImpl& denoiser, const torch::Tensor& x1,
                                  const std::vector<ImageKv>& kv, std::uint64_t, torch::Device) {
  const int64_t n = x1.size(0);
  torch::Tensor pred = denoiser.forward(torch::zeros_like(x1), torch::zeros({n}, x1.options()), kv);
  return torch::mse_loss(pred, x1);
}

// How well the motion mask of `net` separates moving from static points on the first
// stats_scenes training rows (a training-set figure, for the log).
std::string MotionMaskReport(TrackNet& net, const TrainData& data, const torch::Tensor& qgrid,
                             const TrainConfig& cfg, const std::string& stage) {
  torch::NoGradGuard no_grad;
  net->denoiser->eval();
  const torch::Device device = qgrid.device();
  const int64_t n = std::min<int64_t>(cfg.stats_scenes, data.Rows());
  double right = 0, all = 0, moving = 0, found = 0, predicted = 0;
  for (int64_t i = 0; i < n; i += 32) {
    const int64_t m = std::min<int64_t>(32, n - i);
    torch::Tensor im = RowImages(data, RowRange(i, m), device);
    torch::Tensor truth = MovingPoints(data.tracks.narrow(0, i, m).to(device));
    torch::Tensor pred = (net->denoiser->MotionLogits(im, qgrid) > 0).to(truth.dtype());
    right += (pred == truth).sum().item<double>();
    all += truth.numel();
    moving += truth.sum().item<double>();
    predicted += pred.sum().item<double>();
    found += (pred * truth).sum().item<double>();
  }
  net->denoiser->train();
  std::ostringstream os;
  os.precision(4);
  os << "[" << stage << "] motion mask on " << n << " training futures: " << 100 * right / all
     << " % of points right; moving points found " << 100 * found / std::max(1.0, moving)
     << " %, predicted moving that move " << 100 * found / std::max(1.0, predicted) << " %";
  return os.str();
}

StageResult TrainDenoiser(const TrainStage& stage, StageContext& context, Objective objective) {
  const TrainConfig& cfg = context.config;
  const StageConfig& settings = cfg.*stage.settings;
  const torch::Device device = context.device;
  ModelConfig mc = cfg.model;
  mc.variant = *stage.variant;
  if (stage.uses_vae) {
    LoadVaeStatistics(context, stage.name);
    mc.latent_mean = context.latent_mean;
    mc.latent_std = context.latent_std;
  }
  TrackNet net(mc, fs::path());
  if (stage.uses_vae) {
    LoadModule(*net->vae, VaeWeightsFile(cfg));
    for (auto& p : net->vae->parameters()) p.set_requires_grad(false);
    net->vae->eval();
  }
  net->to(device);
  net->denoiser->train();
  const torch::Tensor qgrid = QueryGrid(mc, device);
  StageRun run;
  run.name = stage.name;
  run.stage = settings;
  run.params = net->denoiser->parameters();
  run.state_module = net->denoiser.get();
  run.loss = [&](int, std::uint64_t seed) {
    Batch b = MakeBatch(context.data, settings.batch_size, seed, device, settings.flip);
    torch::Tensor x1;
    {
      torch::NoGradGuard no_grad;
      torch::Tensor post_noise;
      if (stage.uses_vae) {
        // a posterior sample, like the VAE's decoder saw in training
        post_noise =
            Randn({b.u.size(0), mc.frames, mc.LatentGrid() * mc.LatentGrid(), mc.latent_channels},
                  seed ^ 1, device);
      }
      x1 = net->TracksToTokens(b.u, b.images, post_noise);
    }
    const auto kv = net->denoiser->ImageContext(b.images);
    // the motion mask learns which points move, next to the denoiser (every variant)
    torch::Tensor mask_loss = torch::zeros({}, x1.options());
    if (mc.motion_mask_width > 0)
      mask_loss = torch::binary_cross_entropy_with_logits(
          net->denoiser->MotionLogits(b.images, qgrid), MovingPoints(b.u));
    return objective(*net->denoiser, x1, kv, seed, device) + mask_loss;
  };
  const fs::path checkpoint = cfg.out / VariantName(mc.variant);
  run.save = [&](const StageResult& r) {
    OrderedJson record = context.record;
    record["stage"] = ToJson(r);
    record["stage"]["complete"] = r.steps >= settings.steps;
    SaveCheckpoint(checkpoint, net, record);
  };
  const StageResult result = RunStage(cfg, run, StageIdentity(cfg, stage), context.log);
  if (result.complete && mc.motion_mask_width > 0)
    context.log(MotionMaskReport(net, context.data, qgrid, cfg, stage.name));
  context.log("[" + std::string(stage.name) + "] checkpoint: " + checkpoint.string());
  return result;
}

}  // namespace

StageResult TrainFlowStage(const TrainStage& stage, StageContext& context) {
  return TrainDenoiser(stage, context, &FlowObjective);
}

StageResult TrainRegressionStage(const TrainStage& stage, StageContext& context) {
  return TrainDenoiser(stage, context, &RegressionObjective);
}

}  // namespace ft::model
