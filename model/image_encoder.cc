#include "model/image_encoder.h"

#include "core/error.h"

namespace ft::model {

namespace nn = torch::nn;

ImageEncoderImpl::ImageEncoderImpl(const ModelConfig& c, int width, int frames,
                                   const std::filesystem::path& script_dir) {
  int tokens = c.image_tokens;
  difference_ = frames == 2 && c.frame_input == "difference";
  if (c.torchscript_encoder.empty()) {
    // stem: 4x4 patches, then one stride-2 stage per halving down to image_tokens per side
    const int w0 = c.cnn_width;
    nn::Sequential s;
    s->push_back(nn::Conv2d(nn::Conv2dOptions(difference_ ? 6 : 3, w0, 4).stride(4)));
    s->push_back(nn::SiLU());
    s->push_back(nn::Conv2d(nn::Conv2dOptions(w0, w0, 3).padding(1)));
    s->push_back(nn::SiLU());
    int ch = w0;
    for (int side = c.image_size / 4; side > c.image_tokens; side /= 2) {
      const int next = std::min(2 * ch, 4 * w0);
      s->push_back(nn::Conv2d(nn::Conv2dOptions(ch, next, 3).stride(2).padding(1)));
      s->push_back(nn::SiLU());
      s->push_back(nn::Conv2d(nn::Conv2dOptions(next, next, 3).padding(1)));
      s->push_back(nn::SiLU());
      ch = next;
    }
    s->push_back(nn::Conv2d(nn::Conv2dOptions(ch, width, 1)));
    cnn_ = register_module("cnn", s);
  } else {
    const std::filesystem::path path = script_dir / c.torchscript_encoder;
    try {
      script_ = std::make_shared<torch::jit::Module>(torch::jit::load(path.string()));
    } catch (const c10::Error& e) {
      throw InputError("model::ImageEncoder: cannot load TorchScript encoder " + path.string() +
                       ": " + e.what_without_backtrace());
    }
    script_->eval();
    for (auto p : script_->parameters()) p.set_requires_grad(false);
    project_ = register_module("project", nn::Linear(c.torchscript_channels, width));
    tokens = c.torchscript_tokens;
  }
  pos_ = register_parameter("pos", torch::randn({1, 1, tokens * tokens, width}) * 0.02);
  const int token_sets = difference_ ? 1 : frames;
  frame_emb_ = register_parameter("frame_emb", torch::randn({1, token_sets, 1, width}) * 0.02);
}

void ImageEncoderImpl::MoveScript(torch::Device device) {
  if (script_) script_->to(device);
}

torch::Tensor ImageEncoderImpl::forward(const torch::Tensor& images) {
  const int64_t b = images.size(0);
  int64_t f = images.size(1);
  torch::Tensor x;
  if (difference_) {
    FT_CHECK_MSG(f == 2, "frames " << f << " != 2 (frame_input \"difference\")");
    const torch::Tensor f0 = images.select(1, 0);
    x = torch::cat({f0, images.select(1, 1) - f0}, 1);  // [B, 6, S, S]
    f = 1;
  } else {
    FT_CHECK_MSG(f <= frame_emb_.size(1), "frames " << f << " > " << frame_emb_.size(1));
    x = images.reshape({b * f, images.size(2), images.size(3), images.size(4)});
  }
  torch::Tensor feat;
  if (script_) {
    torch::NoGradGuard no_grad;
    feat = script_->forward({x}).toTensor();
    if (feat.dim() != 4)
      throw InputError("model::ImageEncoder: the TorchScript encoder must return [B, C, h, w]");
  } else {
    feat = cnn_->forward(x);
  }
  // [B*F, C, h, w] -> [B, F, h*w, C]
  feat = feat.flatten(2).transpose(1, 2).reshape({b, f, -1, feat.size(1)});
  if (script_) feat = project_->forward(feat);
  FT_CHECK_MSG(feat.size(2) == pos_.size(2),
               "image tokens " << feat.size(2) << " != " << pos_.size(2));
  feat = feat + pos_ + frame_emb_.narrow(1, 0, f);
  return feat.reshape({b, -1, feat.size(3)});
}

torch::Tensor FramesToTensor(const std::vector<const std::uint8_t*>& rgb, int resolution,
                             int image_size) {
  const int64_t f = static_cast<int64_t>(rgb.size());
  torch::Tensor out = torch::empty({1, f, 3, resolution, resolution}, torch::kUInt8);
  for (int64_t i = 0; i < f; ++i) {
    // HWC bytes -> CHW
    torch::Tensor hwc = torch::from_blob(const_cast<std::uint8_t*>(rgb[i]),
                                         {resolution, resolution, 3}, torch::kUInt8);
    out[0][i].copy_(hwc.permute({2, 0, 1}));
  }
  torch::Tensor x = out.to(torch::kFloat32).div_(127.5).sub_(1.0);
  if (image_size != resolution) {
    const int k = resolution / image_size;
    x = torch::avg_pool2d(x.view({f, 3, resolution, resolution}), k)
            .view({1, f, 3, image_size, image_size});
  }
  return x;
}

}  // namespace ft::model
