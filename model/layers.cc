#include "model/layers.h"

#include <cmath>

#include "core/error.h"

namespace ft::model {

namespace nn = torch::nn;

torch::Tensor RmsNorm(const torch::Tensor& x, double eps) {
  return x * torch::rsqrt(x.pow(2).mean(-1, /*keepdim=*/true) + eps);
}

AttentionImpl::AttentionImpl(int width, int heads, bool cross) : width_(width), heads_(heads) {
  FT_CHECK(width % heads == 0);
  if (cross) {
    q_ = register_module("q", nn::Linear(width, width));
    kv_ = register_module("kv", nn::Linear(width, 2 * width));
  } else {
    qkv_ = register_module("qkv", nn::Linear(width, 3 * width));
  }
  out_ = register_module("out", nn::Linear(width, width));
  q_gain_ = register_parameter("q_gain", torch::ones({width / heads}));
  k_gain_ = register_parameter("k_gain", torch::ones({width / heads}));
}

torch::Tensor AttentionImpl::Attend(const torch::Tensor& q, const torch::Tensor& k,
                                    const torch::Tensor& v) {
  // q [B, H, L, Dh], k/v [B, H, M, Dh]; QK-norm already applied to k
  const double scale = 1.0 / std::sqrt(static_cast<double>(width_ / heads_));
  torch::Tensor qn = RmsNorm(q) * (q_gain_ * scale);
  // (a broadcast multiply-and-sum for the short factorised sequences was measured slower)
  torch::Tensor attn = torch::softmax(torch::matmul(qn, k.transpose(-1, -2)), -1);
  return torch::matmul(attn, v);  // [B, H, L, Dh]
}

torch::Tensor AttentionImpl::SelfAttend(const torch::Tensor& x) {
  const int64_t b = x.size(0), l = x.size(1), dh = width_ / heads_;
  // [B, L, 3, H, Dh] -> 3 x [B, H, L, Dh]
  torch::Tensor qkv = qkv_->forward(x).view({b, l, 3, heads_, dh}).permute({2, 0, 3, 1, 4});
  torch::Tensor k = RmsNorm(qkv[1]) * k_gain_;
  torch::Tensor y = Attend(qkv[0], k, qkv[2]);
  return out_->forward(y.transpose(1, 2).reshape({b, l, width_}));
}

ImageKv AttentionImpl::ImageKeysValues(const torch::Tensor& image_tokens) {
  const int64_t b = image_tokens.size(0), m = image_tokens.size(1), dh = width_ / heads_;
  torch::Tensor kv =
      kv_->forward(image_tokens).view({b, m, 2, heads_, dh}).permute({2, 0, 3, 1, 4});
  return ImageKv{RmsNorm(kv[0]) * k_gain_, kv[1].contiguous()};
}

torch::Tensor AttentionImpl::CrossAttend(const torch::Tensor& x, const ImageKv& kv) {
  const int64_t b = x.size(0), l = x.size(1), dh = width_ / heads_;
  torch::Tensor q = q_->forward(x).view({b, l, heads_, dh}).transpose(1, 2);
  torch::Tensor y = Attend(q, kv.k, kv.v);
  return out_->forward(y.transpose(1, 2).reshape({b, l, width_}));
}

SpatioTemporalBlockImpl::SpatioTemporalBlockImpl(int width, int heads, int mlp_ratio, bool temporal,
                                                 bool adaptive)
    : width_(width), temporal_(temporal), adaptive_(adaptive) {
  self_ = register_module("self_attn", Attention(width, heads, false));
  cross_ = register_module("cross_attn", Attention(width, heads, true));
  fc1_ = register_module("fc1", nn::Linear(width, mlp_ratio * width));
  fc2_ = register_module("fc2", nn::Linear(mlp_ratio * width, width));
  // modulation (shift, scale, gate) x (self, cross, mlp); gates start small so each block
  // starts close to the identity (the adaLN-zero idea of DiT, with a non-zero gate so that
  // every branch receives gradients from the first step)
  torch::Tensor init = torch::zeros({1, 9, width});
  for (int g : {2, 5, 8}) init.index_put_({0, g}, 0.1);
  if (adaptive) {
    modulation_ = register_module("modulation", nn::Linear(width, 9 * width));
    torch::NoGradGuard no_grad;
    modulation_->weight.zero_();
    modulation_->bias.copy_(init.view({9 * width}));
  } else {
    constants_ = register_parameter("constants", init);
  }
}

torch::Tensor SpatioTemporalBlockImpl::forward(const torch::Tensor& x, const torch::Tensor& cond,
                                               const ImageKv& kv) {
  const int64_t n = x.size(0), t = x.size(1), s = x.size(2), w = width_;
  torch::Tensor mod = adaptive_ ? modulation_->forward(torch::silu(cond)).view({n, 9, 1, 1, w})
                                : constants_.view({1, 9, 1, 1, w});
  auto m = [&](int i) { return mod.select(1, i); };  // [N or 1, 1, 1, W]

  // self-attention over space (frames folded into the batch) or over time (cells folded)
  torch::Tensor h = RmsNorm(x) * (1 + m(1)) + m(0);
  if (temporal_) {
    h = h.permute({0, 2, 1, 3}).reshape({n * s, t, w});
    h = self_->SelfAttend(h).view({n, s, t, w}).permute({0, 2, 1, 3});
  } else {
    h = self_->SelfAttend(h.reshape({n * t, s, w})).view({n, t, s, w});
  }
  torch::Tensor y = x + m(2) * h;

  // gated cross-attention: all tokens of the samples of one scene query its image tokens
  const int64_t scenes = kv.k.size(0);
  FT_CHECK_MSG(n % scenes == 0, "samples " << n << " not a multiple of scenes " << scenes);
  h = RmsNorm(y) * (1 + m(4)) + m(3);
  h = cross_->CrossAttend(h.reshape({scenes, (n / scenes) * t * s, w}), kv).view({n, t, s, w});
  y = y + m(5) * h;

  // pointwise MLP
  h = RmsNorm(y) * (1 + m(7)) + m(6);
  h = fc2_->forward(torch::gelu(fc1_->forward(h), "tanh"));
  return y + m(8) * h;
}

SpatioTemporalTransformerImpl::SpatioTemporalTransformerImpl(int width, int heads, int blocks,
                                                             int mlp_ratio, int frames, int cells,
                                                             bool adaptive) {
  pos_space_ = register_parameter("pos_space", torch::randn({1, 1, cells, width}) * 0.02);
  pos_time_ = register_parameter("pos_time", torch::randn({1, frames, 1, width}) * 0.02);
  blocks_ = register_module("blocks", nn::ModuleList());
  for (int i = 0; i < blocks; ++i) {
    SpatioTemporalBlock b(width, heads, mlp_ratio, /*temporal=*/i % 2 == 1, adaptive);
    blocks_->push_back(b);
    block_list_.push_back(b);
  }
}

std::vector<ImageKv> SpatioTemporalTransformerImpl::ImageKeysValues(
    const torch::Tensor& image_tokens) {
  std::vector<ImageKv> kv;
  for (auto& b : block_list_) kv.push_back(b->ImageKeysValues(image_tokens));
  return kv;
}

torch::Tensor SpatioTemporalTransformerImpl::forward(torch::Tensor x, const torch::Tensor& cond,
                                                     const std::vector<ImageKv>& kv) {
  FT_CHECK(kv.size() == block_list_.size());
  x = x + pos_space_ + pos_time_;
  for (std::size_t i = 0; i < block_list_.size(); ++i) x = block_list_[i]->forward(x, cond, kv[i]);
  return RmsNorm(x);
}

TimeEmbeddingImpl::TimeEmbeddingImpl(int width, int frequencies) : frequencies_(frequencies) {
  fc1_ = register_module("fc1", nn::Linear(2 * frequencies, width));
  fc2_ = register_module("fc2", nn::Linear(width, width));
}

torch::Tensor TimeEmbeddingImpl::forward(const torch::Tensor& t) {
  // frequencies exp(-log(10000) * i / F), i = 0 .. F-1, applied to 1000 t (DiT's convention)
  torch::Tensor i = torch::arange(frequencies_, t.options());
  torch::Tensor freqs = torch::exp(-std::log(10000.0) * i / frequencies_);
  torch::Tensor args = (t * 1000.0).unsqueeze(-1) * freqs;
  torch::Tensor emb = torch::cat({torch::cos(args), torch::sin(args)}, -1);
  return fc2_->forward(torch::silu(fc1_->forward(emb)));
}

torch::Tensor PatchifyGrid(const torch::Tensor& x, int patch) {
  // [N, T, G, G, C] -> [N, T, G/r, r, G/r, r, C] -> [N, T, G/r, G/r, r, r, C]
  const int64_t n = x.size(0), t = x.size(1), g = x.size(2), c = x.size(4), gl = g / patch;
  return x.reshape({n, t, gl, patch, gl, patch, c})
      .permute({0, 1, 2, 4, 3, 5, 6})
      .reshape({n, t, gl * gl, patch * patch * c});
}

torch::Tensor UnpatchifyGrid(const torch::Tensor& tokens, int patch, int grid, int channels) {
  const int64_t n = tokens.size(0), t = tokens.size(1), gl = grid / patch;
  return tokens.reshape({n, t, gl, gl, patch, patch, channels})
      .permute({0, 1, 2, 4, 3, 5, 6})
      .reshape({n, t, grid, grid, channels});
}

}  // namespace ft::model
