#include "model/motion_mask.h"

#include <cmath>

#include "core/error.h"

namespace ft::model {

namespace nn = torch::nn;
namespace F = torch::nn::functional;

namespace {
constexpr double kMovingThreshold = 1e-5;  // normalised units (MovingPoints)

nn::Conv2d Conv(int in, int out, int stride) {
  return nn::Conv2d(nn::Conv2dOptions(in, out, 3).stride(stride).padding(1));
}
}  // namespace

PixelFeaturesImpl::PixelFeaturesImpl(int w) {
  FT_CHECK(w >= 2);
  // fine: full size, then half size (receptive field ~11 px of the downsampled frame)
  fine_ = register_module("fine", nn::Sequential(Conv(3, w / 2, 1), nn::SiLU(), Conv(w / 2, w, 2),
                                                 nn::SiLU(), Conv(w, w, 1), nn::SiLU()));
  // coarse: from the fine features down to 1/8 (context: shadows, object extents)
  coarse_ = register_module("coarse", nn::Sequential(Conv(w, w, 2), nn::SiLU(), Conv(w, w, 2),
                                                     nn::SiLU(), Conv(w, w, 1), nn::SiLU()));
}

torch::Tensor PixelFeaturesImpl::Map(const torch::Tensor& images) {
  torch::Tensor fine = fine_->forward(images.select(1, 0));  // from [B, 3, S, S]
  torch::Tensor coarse = coarse_->forward(fine);
  return fine + F::interpolate(coarse, F::InterpolateFuncOptions()
                                           .size(std::vector<int64_t>{fine.size(2), fine.size(3)})
                                           .mode(torch::kBilinear)
                                           .align_corners(false));
}

torch::Tensor PixelFeaturesImpl::AtPoints(const torch::Tensor& map, const torch::Tensor& grid) {
  const int64_t b = map.size(0), g = grid.size(0);
  // grid_sample's normalised coordinates with align_corners = false put -1 and +1 on the
  // outer pixel edges: the same convention as the query grid (x = 2 px / resolution - 1)
  torch::Tensor where = grid.unsqueeze(0).expand({b, g, g, 2}).to(map.dtype());
  return F::grid_sample(map, where,
                        F::GridSampleFuncOptions()
                            .mode(torch::kBilinear)
                            .padding_mode(torch::kBorder)
                            .align_corners(false));
}

MotionMaskImpl::MotionMaskImpl(const ModelConfig& c) : PixelFeaturesImpl(c.motion_mask_width) {
  const int w = c.motion_mask_width;
  head_ = register_module("head", nn::Sequential(nn::Conv2d(nn::Conv2dOptions(w, w, 1)), nn::SiLU(),
                                                 nn::Conv2d(nn::Conv2dOptions(w, 1, 1))));
}

torch::Tensor MotionMaskImpl::forward(const torch::Tensor& images, const torch::Tensor& grid) {
  return head_->forward(AtPoints(Map(images), grid)).squeeze(1);  // [B, G, G]
}

torch::Tensor MovingPoints(const torch::Tensor& u) {
  torch::Tensor disp = (u - u.narrow(1, 0, 1)).abs();
  return (disp.amax({1, 4}) > kMovingThreshold).to(u.dtype());
}

torch::Tensor GateFromLogits(const torch::Tensor& logits, double threshold) {
  FT_CHECK(threshold > 0.0 && threshold < 1.0);
  // p > threshold  <=>  logit > log(threshold / (1 - threshold))
  const double cut = std::log(threshold / (1.0 - threshold));
  return (logits > cut).to(logits.dtype()).unsqueeze(1).unsqueeze(-1);
}

}  // namespace ft::model
