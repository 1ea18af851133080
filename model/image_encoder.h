#pragma once
// Image tokens for cross-attention (internal to ft::model): a small CNN trained from scratch,
// or a frozen user TorchScript encoder followed by a learnt linear projection.
#include <torch/script.h>
#include <torch/torch.h>

#include <filesystem>
#include <memory>

#include "model/model_config.h"

namespace ft::model {

class ImageEncoderImpl : public torch::nn::Module {
 public:
  // `frames`: conditioning frames it accepts (learnable frame-index embeddings are added to
  // their tokens); with 2 frames and config.frame_input "difference" the CNN takes frame 0
  // and frame 1 minus frame 0 as one 6-channel image instead. `script_dir`: folder holding
  // config.torchscript_encoder, if one is used.
  ImageEncoderImpl(const ModelConfig& config, int width, int frames,
                   const std::filesystem::path& script_dir);

  // images float [B, F, 3, S, S] in [-1, 1] (S = image_size, F <= frames) -> tokens
  // [B, F * M, W], M = tokens per frame; "difference": F = 2 -> [B, M, W].
  torch::Tensor forward(const torch::Tensor& images);

  // The TorchScript module is not a registered submodule: move it along with the encoder.
  void MoveScript(torch::Device device);

 private:
  torch::Tensor Cnn(const torch::Tensor& x);

  torch::nn::Sequential cnn_{nullptr};
  torch::nn::Linear project_{nullptr};  // TorchScript channels -> width
  std::shared_ptr<torch::jit::Module> script_;
  torch::Tensor pos_, frame_emb_;
  bool difference_ = false;  // frames 0 and 1 enter as [frame 0, frame 1 - frame 0]
};
TORCH_MODULE(ImageEncoder);

// Converts 8-bit RGB frames (all `resolution` x `resolution`) to the network input
// float [1, F, 3, S, S] in [-1, 1], area-downsampling by resolution / S.
torch::Tensor FramesToTensor(const std::vector<const std::uint8_t*>& rgb, int resolution,
                             int image_size);

}  // namespace ft::model
