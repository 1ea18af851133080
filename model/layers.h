#pragma once
// Building blocks of the track model's transformers (internal to ft::model, LibTorch API).
//
// Token layout: trajectory tokens are [N, T, S, W] (N samples, T frames, S = Gl * Gl latent
// grid cells, W the width). Image tokens are [B, M, W] for B scenes; the N samples are
// grouped by scene, N = B * reps, samples of scene b at rows b * reps .. b * reps + reps - 1.
#include <torch/torch.h>

#include <vector>

namespace ft::model {

// x / rms(x) over the last dimension, without affine parameters.
torch::Tensor RmsNorm(const torch::Tensor& x, double eps = 1e-6);

// Keys and values of one cross-attention layer for a batch of scenes: [B, H, M, Dh] each.
// Computed once per scene and reused for every sample and every sampling step.
struct ImageKv {
  torch::Tensor k;
  torch::Tensor v;
};

// Multi-head attention with QK-norm (RMSNorm with a learnable gain on queries and keys),
// written as contiguous batched matmuls.
class AttentionImpl : public torch::nn::Module {
 public:
  // cross: queries from the tokens, keys/values from image tokens (separate projections).
  AttentionImpl(int width, int heads, bool cross);

  // Self-attention over the middle axis of x [B, L, W] -> [B, L, W].
  torch::Tensor SelfAttend(const torch::Tensor& x);
  // Image keys/values from image tokens [B, M, W].
  ImageKv ImageKeysValues(const torch::Tensor& image_tokens);
  // Cross-attention of queries x [B, L, W] (all tokens of the samples of each scene) to kv.
  torch::Tensor CrossAttend(const torch::Tensor& x, const ImageKv& kv);

 private:
  torch::Tensor Attend(const torch::Tensor& q, const torch::Tensor& k, const torch::Tensor& v);

  int width_, heads_;
  torch::nn::Linear qkv_{nullptr}, q_{nullptr}, kv_{nullptr}, out_{nullptr};
  torch::Tensor q_gain_, k_gain_;
};
TORCH_MODULE(Attention);

// One factorised spatio-temporal block: self-attention (over space, or over time), gated
// cross-attention to the image tokens, pointwise MLP; each preceded by RMSNorm with a
// shift/scale modulation and followed by a gate. Modulation comes from `cond` [N, W] through
// a block-specific linear layer (denoiser, adaLN) or from learnable constants (autoencoder).
class SpatioTemporalBlockImpl : public torch::nn::Module {
 public:
  SpatioTemporalBlockImpl(int width, int heads, int mlp_ratio, bool temporal, bool adaptive);

  // x [N, T, S, W]; cond [N, W] (adaptive blocks; ignored otherwise); kv for B = N / reps
  // scenes. Returns [N, T, S, W].
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& cond, const ImageKv& kv);
  ImageKv ImageKeysValues(const torch::Tensor& image_tokens) {
    return cross_->ImageKeysValues(image_tokens);
  }

 private:
  int width_;
  bool temporal_, adaptive_;
  Attention self_{nullptr}, cross_{nullptr};
  torch::nn::Linear fc1_{nullptr}, fc2_{nullptr};
  torch::nn::Linear modulation_{nullptr};  // adaptive: W -> 9 W
  torch::Tensor constants_;                // constant modulation [1, 9, W]
};
TORCH_MODULE(SpatioTemporalBlock);

// A stack of blocks (spatial first, then alternating) with learnable positional embeddings
// for latent grid cells and frames, added to the input.
class SpatioTemporalTransformerImpl : public torch::nn::Module {
 public:
  SpatioTemporalTransformerImpl(int width, int heads, int blocks, int mlp_ratio, int frames,
                                int cells, bool adaptive);
  // One ImageKv per block for image tokens [B, M, W].
  std::vector<ImageKv> ImageKeysValues(const torch::Tensor& image_tokens);
  // x [N, T, S, W] -> [N, T, S, W] (RMS-normalised output).
  torch::Tensor forward(torch::Tensor x, const torch::Tensor& cond, const std::vector<ImageKv>& kv);

 private:
  torch::Tensor pos_space_, pos_time_;
  torch::nn::ModuleList blocks_;
  std::vector<SpatioTemporalBlock> block_list_;
};
TORCH_MODULE(SpatioTemporalTransformer);

// Sinusoidal embedding of t in [0, 1] (scaled by 1000) followed by an MLP: [N] -> [N, W].
class TimeEmbeddingImpl : public torch::nn::Module {
 public:
  TimeEmbeddingImpl(int width, int frequencies = 128);
  torch::Tensor forward(const torch::Tensor& t);

 private:
  int frequencies_;
  torch::nn::Linear fc1_{nullptr}, fc2_{nullptr};
};
TORCH_MODULE(TimeEmbedding);

// Patchify / unpatchify of a point grid: [N, T, G, G, C] <-> [N, T, (G/r)^2, r*r*C].
torch::Tensor PatchifyGrid(const torch::Tensor& x, int patch);
torch::Tensor UnpatchifyGrid(const torch::Tensor& tokens, int patch, int grid, int channels);

}  // namespace ft::model
