#pragma once
// The trajectory VAE (internal to ft::model): normalised coordinates and learnable Fourier
// features, patchified with stride r (no temporal compression), an image-conditioned
// factorised spatio-temporal encoder to a Gaussian latent [N, T, (G/r)^2, D], and a matching
// decoder back to the point grid.
//
// Coordinates are normalised to u = 2 x / resolution - 1; the decoder predicts the
// displacement from the query grid in units of config.displacement_scale.
#include <torch/torch.h>

#include <vector>

#include "model/image_encoder.h"
#include "model/layers.h"
#include "model/model_config.h"
#include "model/motion_mask.h"

namespace ft::model {

class TrajectoryVaeImpl : public torch::nn::Module {
 public:
  TrajectoryVaeImpl(const ModelConfig& config, const std::filesystem::path& script_dir);

  struct Context {
    std::vector<ImageKv> encoder, decoder;
    torch::Tensor pixel_map;  // point decoder: pixel-aligned feature map [B, C, h, w]
  };
  // Image keys/values of frame 0, images [B, F, 3, S, S] (only frame 0 is used). With
  // `for_decoding` false only the encoder's part is made (what Encode needs).
  Context ImageContext(const torch::Tensor& images, bool for_decoding = true);

  // u [N, T, G, G, 2] normalised tracks; grid [G, G, 2] the normalised query grid.
  // Returns (mean, logvar), each [N, T, S, D].
  std::pair<torch::Tensor, torch::Tensor> Encode(const torch::Tensor& u, const torch::Tensor& grid,
                                                 const Context& ctx);
  // z [N, T, S, D] -> normalised tracks [N, T, G, G, 2]. A defined `gate` [N or 1, 1, G, G, 1]
  // multiplies the decoded displacements (model/motion_mask.h): the true moving points in
  // training, the motion mask's prediction when sampling.
  torch::Tensor Decode(const torch::Tensor& z, const torch::Tensor& grid, const Context& ctx,
                       const torch::Tensor& gate = torch::Tensor());

  ImageEncoder image() { return image_; }

 private:
  ModelConfig config_;
  ImageEncoder image_{nullptr};
  torch::Tensor fourier_;  // [2, F/2]
  torch::nn::Conv2d patchify_{nullptr};
  SpatioTemporalTransformer encoder_{nullptr}, decoder_{nullptr};
  torch::nn::Linear to_latent_{nullptr}, from_latent_{nullptr}, to_patch_{nullptr};
  torch::nn::Linear enc_image_{nullptr}, dec_image_{nullptr};
  // point decoder (point_decoder_width > 0)
  torch::Tensor PointDecode(const torch::Tensor& h, const torch::Tensor& grid, const Context& ctx);
  PixelFeatures pixel_{nullptr};
  torch::nn::Linear point_query_{nullptr}, cell_key_{nullptr}, to_motion_{nullptr};
};
TORCH_MODULE(TrajectoryVae);

}  // namespace ft::model
