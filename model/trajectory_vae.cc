#include "model/trajectory_vae.h"

#include <cmath>

#include "core/error.h"

namespace ft::model {

namespace nn = torch::nn;

namespace {
constexpr int kKeyWidth = 32;  // point decoder: query/key width of the point-to-cell attention
}  // namespace

TrajectoryVaeImpl::TrajectoryVaeImpl(const ModelConfig& c, const std::filesystem::path& script_dir)
    : config_(c) {
  const int we = c.vae_encoder.width, wd = c.vae_decoder.width;
  const int cells = c.LatentGrid() * c.LatentGrid();
  image_ = register_module("image", ImageEncoder(c, we, /*frames=*/1, script_dir));
  // learnable Fourier features of the coordinates (Li et al. 2021)
  fourier_ = register_parameter("fourier", torch::randn({2, c.fourier_features / 2}) * 3.0);
  const int in_ch = 4 + c.fourier_features;  // u, displacement, cos, sin
  patchify_ = register_module("patchify",
                              nn::Conv2d(nn::Conv2dOptions(in_ch, we, c.patch).stride(c.patch)));
  encoder_ = register_module(
      "encoder", SpatioTemporalTransformer(we, c.vae_encoder.heads, c.vae_encoder.blocks,
                                           c.vae_encoder.mlp_ratio, c.frames, cells,
                                           /*adaptive=*/false));
  to_latent_ = register_module("to_latent", nn::Linear(we, 2 * c.latent_channels));
  from_latent_ = register_module("from_latent", nn::Linear(c.latent_channels, wd));
  decoder_ = register_module(
      "decoder", SpatioTemporalTransformer(wd, c.vae_decoder.heads, c.vae_decoder.blocks,
                                           c.vae_decoder.mlp_ratio, c.frames, cells,
                                           /*adaptive=*/false));
  // the decoder may have another width than the encoder (and the image encoder)
  torch::NoGradGuard no_grad;
  if (c.point_decoder_width > 0) {
    const int pw = c.point_decoder_width;
    pixel_ = register_module("pixel", PixelFeatures(pw));
    point_query_ = register_module("point_query", nn::Linear(pw + c.fourier_features, kKeyWidth));
    cell_key_ = register_module("cell_key", nn::Linear(wd, kKeyWidth));
    to_motion_ = register_module("to_motion", nn::Linear(wd, 6));
    to_motion_->weight.mul_(0.1);
    to_motion_->bias.zero_();
  } else {
    to_patch_ = register_module("to_patch", nn::Linear(wd, c.patch * c.patch * 2));
    to_patch_->weight.mul_(0.1);
    to_patch_->bias.zero_();
  }
  dec_image_ = register_module("dec_image", nn::Linear(we, wd));
}

TrajectoryVaeImpl::Context TrajectoryVaeImpl::ImageContext(const torch::Tensor& images,
                                                           bool for_decoding) {
  torch::Tensor tokens = RmsNorm(image_->forward(images.narrow(1, 0, 1)));
  Context ctx;
  ctx.encoder = encoder_->ImageKeysValues(tokens);
  if (!for_decoding) return ctx;
  ctx.decoder = decoder_->ImageKeysValues(RmsNorm(dec_image_->forward(tokens)));
  if (pixel_) ctx.pixel_map = pixel_->Map(images);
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
  FT_CHECK(!ctx.decoder.empty());  // a context made with for_decoding = true
  torch::Tensor h = decoder_->forward(from_latent_->forward(z), torch::Tensor(), ctx.decoder);
  torch::Tensor delta = pixel_
                            ? PointDecode(h, grid, ctx)
                            : UnpatchifyGrid(to_patch_->forward(h), config_.patch, config_.grid, 2);
  if (gate.defined()) delta = delta * gate;
  return grid + delta * config_.displacement_scale;
}

torch::Tensor TrajectoryVaeImpl::PointDecode(const torch::Tensor& h, const torch::Tensor& grid,
                                             const Context& ctx) {
  // h [N, T, S, W] decoder tokens; N = B * reps samples of B scenes
  const int64_t n = h.size(0), t = h.size(1), g = grid.size(0), p = g * g;
  const int64_t b = ctx.pixel_map.size(0), reps = n / b;
  FT_CHECK_MSG(n % b == 0, "samples " << n << " not a multiple of scenes " << b);
  // each point's query: its pixel-aligned image features and the Fourier features of its
  // frame-0 position (image-only: the same for every sample and frame)
  const torch::Tensor gp = grid.reshape({p, 2});
  const torch::Tensor proj = torch::matmul(gp, fourier_) * (2.0 * M_PI);
  const torch::Tensor pos = torch::cat({torch::cos(proj), torch::sin(proj)}, -1);  // [P, F]
  torch::Tensor feat = PixelFeaturesImpl::AtPoints(ctx.pixel_map, grid).flatten(2).transpose(1, 2);
  torch::Tensor q =
      point_query_->forward(torch::cat({feat, pos.unsqueeze(0).expand({b, p, -1})}, -1));
  q = q.unsqueeze(1).expand({b, reps, p, kKeyWidth}).reshape({n, p, kKeyWidth});
  // which cells' motion a point takes: attention over the sample's cells, keys from the
  // time-averaged tokens (a point belongs to the same object in every frame)
  const torch::Tensor k = cell_key_->forward(h.mean(1));  // [N, S, K]
  const torch::Tensor alpha =
      torch::softmax(torch::matmul(q, k.transpose(1, 2)) / std::sqrt(double{kKeyWidth}), -1);
  // an affine motion per cell and frame, mixed per point: [N, 1, P, S] x [N, T, S, 6]
  const torch::Tensor a =
      torch::matmul(alpha.unsqueeze(1), to_motion_->forward(h));  // [N, T, P, 6]
  const torch::Tensor x0 = gp.select(1, 0), y0 = gp.select(1, 1);
  torch::Tensor dx = a.select(-1, 0) * x0 + a.select(-1, 1) * y0 + a.select(-1, 2);
  torch::Tensor dy = a.select(-1, 3) * x0 + a.select(-1, 4) * y0 + a.select(-1, 5);
  torch::Tensor delta = torch::stack({dx, dy}, -1).reshape({n, t, g, g, 2});
  // frame 0 is the query grid itself
  return torch::cat({torch::zeros_like(delta.narrow(1, 0, 1)), delta.narrow(1, 1, t - 1)}, 1);
}

}  // namespace ft::model
