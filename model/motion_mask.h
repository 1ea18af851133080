#pragma once
// Which query points move (internal to ft::model, LibTorch API).
//
// The camera is static, so in every future the floor's points stay exactly where they are
// (their displacement is 0.0, not merely small), and about 90 % of a movi-a grid is floor.
// A generator that has to produce those zeros itself leaves them drifting by a few pixels,
// which dominates the point-wise errors and gives every floor point a motion vote in FVMD.
// The motion mask predicts, from frame 0 alone, the probability that each query point
// moves; generated displacements are multiplied by the thresholded mask (the "gate"), so a
// point judged static is exactly static. It is learnt, like the rest of the network, from the
// training tracks (target: the point moves at all in its future); ground-truth masks are
// never used at sampling time.
//
// Network: a small fully convolutional net on the downsampled frame (a fine stage at half
// the image size plus a coarse stage at 1/8 for context, summed), its features sampled
// bilinearly at the exact query point positions (pixel-aligned, unlike the 8x8 image tokens
// of the transformers), and a per-point MLP giving one logit per point.
#include <torch/torch.h>

#include "model/model_config.h"

namespace ft::model {

// Pixel-aligned image features: the CNN (fine + coarse stages) and the bilinear sampling at
// the query points. Shared by the motion mask and the VAE's point decoder.
class PixelFeaturesImpl : public torch::nn::Module {
 public:
  explicit PixelFeaturesImpl(int width);
  // images [B, F, 3, S, S] in [-1, 1] (frame 0 is used) -> feature map [B, width, S/2, S/2]
  torch::Tensor Map(const torch::Tensor& images);
  // The map sampled at the normalised query grid [G, G, 2] (x, y) -> [B, width, G, G].
  static torch::Tensor AtPoints(const torch::Tensor& map, const torch::Tensor& grid);

 private:
  torch::nn::Sequential fine_{nullptr}, coarse_{nullptr};
};
TORCH_MODULE(PixelFeatures);

class MotionMaskImpl : public PixelFeaturesImpl {
 public:
  explicit MotionMaskImpl(const ModelConfig& config);
  // images [B, F, 3, S, S] in [-1, 1] (frame 0 is used), grid [G, G, 2] the normalised query
  // grid (x, y) -> logits [B, G, G].
  torch::Tensor forward(const torch::Tensor& images, const torch::Tensor& grid);

 private:
  torch::nn::Sequential head_{nullptr};
};
TORCH_MODULE(MotionMask);

// The training target: 1 where a point of normalised tracks u [N, T, G, G, 2] moves at all
// (by more than 1e-5 normalised units, about 0.001 px at 256 px), else 0. float [N, G, G].
torch::Tensor MovingPoints(const torch::Tensor& u);

// The gate for logits [N, G, G]: 1 where the predicted probability of moving is above
// `threshold` (ModelConfig::motion_gate_threshold), else exactly 0; float [N, 1, G, G, 1]
// (broadcasts over frames and coordinates).
torch::Tensor GateFromLogits(const torch::Tensor& logits, double threshold = 0.5);

}  // namespace ft::model
