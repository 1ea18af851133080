#include "model/denoiser.h"

namespace ft::model {

namespace nn = torch::nn;

DenoiserImpl::DenoiserImpl(const ModelConfig& c, const std::filesystem::path& script_dir) {
  const int w = c.denoiser.width, ch = c.TokenChannels();
  const int cells = c.LatentGrid() * c.LatentGrid();
  image_ = register_module("image", ImageEncoder(c, w, c.cond_frames, script_dir));
  in_ = register_module("in_proj", nn::Linear(ch, w));  // not "in": a TorchScript keyword
  time_ = register_module("time", TimeEmbedding(w));
  net_ = register_module("net", SpatioTemporalTransformer(w, c.denoiser.heads, c.denoiser.blocks,
                                                          c.denoiser.mlp_ratio, c.frames, cells,
                                                          /*adaptive=*/true));
  final_mod_ = register_module("final_mod", nn::Linear(w, 2 * w));
  out_ = register_module("out", nn::Linear(w, ch));
  if (c.motion_mask_width > 0) mask_ = register_module("motion_mask", MotionMask(c));
  torch::NoGradGuard no_grad;
  final_mod_->weight.zero_();
  final_mod_->bias.zero_();
  out_->weight.zero_();
  out_->bias.zero_();
}

std::vector<ImageKv> DenoiserImpl::ImageContext(const torch::Tensor& images) {
  return net_->ImageKeysValues(RmsNorm(image_->forward(images)));
}

torch::Tensor DenoiserImpl::MotionLogits(const torch::Tensor& images, const torch::Tensor& grid) {
  return mask_ ? mask_->forward(images, grid) : torch::Tensor();
}

torch::Tensor DenoiserImpl::forward(const torch::Tensor& x, const torch::Tensor& t,
                                    const std::vector<ImageKv>& kv) {
  const int64_t n = x.size(0);
  torch::Tensor cond = time_->forward(t);
  torch::Tensor h = net_->forward(in_->forward(x), cond, kv);
  // final adaptive shift/scale, then the output projection
  auto mod = final_mod_->forward(torch::silu(cond)).view({n, 2, 1, 1, -1});
  h = h * (1 + mod.select(1, 1)) + mod.select(1, 0);
  return out_->forward(h);
}

}  // namespace ft::model
