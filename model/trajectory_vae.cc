#include "model/trajectory_vae.h"

#include <cmath>

namespace ft::model {

namespace nn = torch::nn;

TrajectoryVaeImpl::TrajectoryVaeImpl(const ModelConfig& c,
                                     const std::filesystem::path& script_dir)
    : config_(c) {
  const int we = c.vae_encoder.width, wd = c.vae_decoder.width;
  const int cells = c.LatentGrid() * c.LatentGrid();
  image_ = register_module("image", ImageEncoder(c, we, /*frames=*/1, script_dir));
  // learnable Fourier features of the coordinates (Li et al. 2021)
  fourier_ = register_parameter("fourier", torch::randn({2, c.fourier_features / 2}) * 3.0);
  const int in_ch = 4 + c.fourier_features;  // u, displacement, cos, sin
  patchify_ = register_module(
      "patchify", nn::Conv2d(nn::Conv2dOptions(in_ch, we, c.patch).stride(c.patch)));
  encoder_ = register_module("encoder", SpatioTemporalTransformer(
      we, c.vae_encoder.heads, c.vae_encoder.blocks, c.vae_encoder.mlp_ratio, c.frames, cells,
      /*adaptive=*/false));
  to_latent_ = register_module("to_latent", nn::Linear(we, 2 * c.latent_channels));
  from_latent_ = register_module("from_latent", nn::Linear(c.latent_channels, wd));
  decoder_ = register_module("decoder", SpatioTemporalTransformer(
      wd, c.vae_decoder.heads, c.vae_decoder.blocks, c.vae_decoder.mlp_ratio, c.frames, cells,
      /*adaptive=*/false));
  to_patch_ = register_module("to_patch", nn::Linear(wd, c.patch * c.patch * 2));
  // the decoder may have another width than the encoder (and the image encoder)
  dec_image_ = register_module("dec_image", nn::Linear(we, wd));
  torch::NoGradGuard no_grad;
  to_patch_->weight.mul_(0.1);
  to_patch_->bias.zero_();
}

TrajectoryVaeImpl::Context TrajectoryVaeImpl::ImageContext(const torch::Tensor& images) {
  torch::Tensor tokens = RmsNorm(image_->forward(images.narrow(1, 0, 1)));
  Context ctx;
  ctx.encoder = encoder_->ImageKeysValues(tokens);
  ctx.decoder = decoder_->ImageKeysValues(RmsNorm(dec_image_->forward(tokens)));
  return ctx;
}

std::pair<torch::Tensor, torch::Tensor> TrajectoryVaeImpl::Encode(const torch::Tensor& u,
                                                                  const torch::Tensor& grid,
                                                                  const Context& ctx) {
  const int64_t n = u.size(0), t = u.size(1), g = u.size(2);
  const int gl = config_.LatentGrid();
  // per point: coordinates, scaled displacement, Fourier features
  torch::Tensor disp = (u - grid) / config_.displacement_scale;
  torch::Tensor proj = torch::matmul(u, fourier_) * (2.0 * M_PI);
  torch::Tensor feat = torch::cat({u, disp, torch::cos(proj), torch::sin(proj)}, -1);
  // fold time into the batch, patchify with stride r, unfold time
  feat = feat.view({n * t, g, g, -1}).permute({0, 3, 1, 2});
  torch::Tensor h = patchify_->forward(feat);  // [N*T, W, Gl, Gl]
  h = h.flatten(2).transpose(1, 2).reshape({n, t, gl * gl, -1});
  h = encoder_->forward(h, torch::Tensor(), ctx.encoder);
  torch::Tensor out = to_latent_->forward(h);
  auto parts = out.chunk(2, -1);
  return {parts[0], parts[1].clamp(-30.0, 20.0)};
}

torch::Tensor TrajectoryVaeImpl::Decode(const torch::Tensor& z, const torch::Tensor& grid,
                                        const Context& ctx, const torch::Tensor& gate) {
  torch::Tensor h = decoder_->forward(from_latent_->forward(z), torch::Tensor(), ctx.decoder);
  torch::Tensor delta = UnpatchifyGrid(to_patch_->forward(h), config_.patch, config_.grid, 2);
  if (gate.defined()) delta = delta * gate;
  return grid + delta * config_.displacement_scale;
}

}  // namespace ft::model
