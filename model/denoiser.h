#pragma once
// The denoiser (internal to ft::model): image-conditioned factorised spatio-temporal
// transformer with adaLN modulation from a sinusoidal time embedding. For flow matching it
// predicts the velocity at (x_t, t); for the regression variant it is called with x = 0, t = 0
// and predicts the target directly.
#include <torch/torch.h>

#include <vector>

#include "model/image_encoder.h"
#include "model/layers.h"
#include "model/model_config.h"
#include "model/motion_mask.h"

namespace ft::model {

class DenoiserImpl : public torch::nn::Module {
 public:
  DenoiserImpl(const ModelConfig& config, const std::filesystem::path& script_dir);

  // Image keys/values for images [B, F, 3, S, S] (F = 1 or 2 conditioning frames).
  std::vector<ImageKv> ImageContext(const torch::Tensor& images);
  // x [N, T, S, C] tokens (N = B * reps), t [N] in [0, 1] -> [N, T, S, C].
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& t,
                        const std::vector<ImageKv>& kv);
  // The motion mask's logits [B, G, G] for images [B, F, 3, S, S] and the query grid
  // [G, G, 2]; undefined when the config has no motion mask (motion_mask_width = 0).
  torch::Tensor MotionLogits(const torch::Tensor& images, const torch::Tensor& grid);

 private:
  ImageEncoder image_{nullptr};
  torch::nn::Linear in_{nullptr}, final_mod_{nullptr}, out_{nullptr};
  TimeEmbedding time_{nullptr};
  SpatioTemporalTransformer net_{nullptr};
  MotionMask mask_{nullptr};  // trained with the denoiser, in every variant
};
TORCH_MODULE(Denoiser);

}  // namespace ft::model
