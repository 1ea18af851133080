#include "model/track_model.h"

#include <torch/torch.h>

#include <sstream>

#include "core/error.h"
#include "core/rng.h"
#include "model/network.h"

namespace ft::model {

namespace fs = std::filesystem;

void SetNumThreads(int threads) {
  if (threads > 0) torch::set_num_threads(threads);
}

struct TrackModel::Impl {
  fs::path dir;
  torch::Device device{torch::kCPU};
  TrackNet net{nullptr};
  OrderedJson training;
};

TrackModel::TrackModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TrackModel::TrackModel(TrackModel&&) noexcept = default;
TrackModel& TrackModel::operator=(TrackModel&&) noexcept = default;
TrackModel::~TrackModel() = default;

TrackModel TrackModel::Load(const fs::path& checkpoint_dir, const std::string& device) {
  auto impl = std::make_unique<Impl>();
  impl->dir = checkpoint_dir;
  try {
    impl->device = torch::Device(device);
  } catch (const c10::Error& e) {
    throw InputError("model::TrackModel::Load(): bad device '" + device + "'");
  }
  if (impl->device.is_cuda() && !torch::cuda::is_available())
    throw InputError("model::TrackModel::Load(): device '" + device +
                     "' requested but CUDA is not available in this LibTorch build");
  impl->net = LoadCheckpoint(checkpoint_dir, &impl->training);
  impl->net->to(impl->device);
  if (impl->net->vae) impl->net->vae->image()->MoveScript(impl->device);
  return TrackModel(std::move(impl));
}

const ModelConfig& TrackModel::config() const { return impl_->net->config(); }

std::int64_t TrackModel::NumParameters() const { return CountParameters(*impl_->net); }

std::string TrackModel::TrainingRecord() const { return impl_->training.dump(2); }

dataset::DataIdentity TrackModel::TrainedOn() const {
  return dataset::DataIdentity::FromTrainingRecord(Json::parse(impl_->training.dump()),
                                                   "the checkpoint's training record");
}

void TrackModel::Save(const fs::path& checkpoint_dir) const {
  impl_->net->to(torch::kCPU);
  SaveCheckpoint(checkpoint_dir, impl_->net, impl_->training);
  impl_->net->to(impl_->device);
}

void TrackModel::CheckCompatible(int frames, int grid_y, int grid_x, int resolution) const {
  const ModelConfig& c = config();
  if (frames == c.frames && grid_y == c.grid && grid_x == c.grid && resolution == c.resolution)
    return;
  std::ostringstream os;
  os << "model::TrackModel: checkpoint " << impl_->dir.string() << " was trained for T=" << c.frames
     << ", grid " << c.grid << "x" << c.grid << ", " << c.resolution
     << " px frames; the data has T=" << frames << ", grid " << grid_y << "x" << grid_x << ", "
     << resolution << " px";
  throw InputError(os.str());
}

std::vector<float> TrackModel::Sample(const Image8& frame0, int k, std::uint64_t seed) const {
  return Sample(std::vector<Image8>{frame0}, k, seed);
}

namespace {

// The first cond_frames of `frames` as the network's image tensor [1, F, 3, S, S].
torch::Tensor ImagesOf(const std::vector<Image8>& frames, const ModelConfig& c, const char* fn) {
  if (static_cast<int>(frames.size()) < c.cond_frames)
    throw InputError(std::string(fn) + "the checkpoint conditions on " +
                     std::to_string(c.cond_frames) + " frames, got " +
                     std::to_string(frames.size()));
  std::vector<const std::uint8_t*> rgb;
  for (int i = 0; i < c.cond_frames; ++i) {
    const Image8& im = frames[i];
    if (im.channels != 3 || im.width != c.resolution || im.height != c.resolution ||
        im.pixels.size() != static_cast<std::size_t>(im.width) * im.height * 3)
      throw InputError(std::string(fn) + "frame " + std::to_string(i) + " is " +
                       std::to_string(im.width) + "x" + std::to_string(im.height) + "x" +
                       std::to_string(im.channels) + ", the checkpoint expects RGB " +
                       std::to_string(c.resolution) + "x" + std::to_string(c.resolution));
    rgb.push_back(im.pixels.data());
  }
  return FramesToTensor(rgb, c.resolution, c.image_size);
}

}  // namespace

std::vector<float> TrackModel::Sample(const std::vector<Image8>& frames, int k,
                                      std::uint64_t seed) const {
  const ModelConfig& c = config();
  const char* fn = "model::TrackModel::Sample(): ";
  if (k < 1) throw InputError(std::string(fn) + "k must be >= 1");
  torch::NoGradGuard no_grad;
  TrackNet& net = impl_->net;
  const torch::Tensor images = ImagesOf(frames, c, fn).to(impl_->device);
  const int64_t t = c.frames, s = c.LatentGrid() * c.LatentGrid(), ch = c.TokenChannels();
  const int64_t per = t * c.grid * c.grid * 2;
  std::vector<float> out(static_cast<std::size_t>(k) * per);

  // the noise of sample i comes from its own counter-based stream (independent of K)
  for (int start = 0; start < k; start += c.sample_chunk) {
    const int n = std::min(c.sample_chunk, k - start);
    torch::Tensor noise = torch::empty({n, t, s, ch}, torch::kFloat32);
    float* p = noise.data_ptr<float>();
    for (int i = 0; i < n; ++i) {
      Rng rng(DeriveSeed(seed, static_cast<std::uint64_t>(start + i)));
      for (int64_t j = 0; j < t * s * ch; ++j) *p++ = static_cast<float>(rng.Normal());
    }
    torch::Tensor u = net->Sample(images, noise.to(impl_->device));
    // normalised -> pixels
    torch::Tensor px = ((u + 1.0) * (0.5 * c.resolution)).to(torch::kCPU).contiguous();
    std::copy(px.data_ptr<float>(), px.data_ptr<float>() + n * per, out.begin() + start * per);
  }
  return out;
}

std::vector<float> TrackModel::Reconstruct(const std::vector<Image8>& frames,
                                           const std::vector<float>& tracks, int k) const {
  const ModelConfig& c = config();
  const char* fn = "model::TrackModel::Reconstruct(): ";
  if (c.variant != Variant::kLatentFlow)
    throw InputError(std::string(fn) + "checkpoint " + impl_->dir.string() + " is a " +
                     VariantName(c.variant) + " model; only the forecaster has a VAE");
  const int64_t per = static_cast<int64_t>(c.frames) * c.grid * c.grid * 2;
  if (k < 1 || tracks.size() != static_cast<std::size_t>(k * per))
    throw InputError(std::string(fn) + "expected " + std::to_string(k) +
                     " futures of [T=" + std::to_string(c.frames) + ", " + std::to_string(c.grid) +
                     ", " + std::to_string(c.grid) + ", 2] floats, got " +
                     std::to_string(tracks.size()) + " floats");
  torch::NoGradGuard no_grad;
  TrackNet& net = impl_->net;
  const torch::Tensor images = ImagesOf(frames, c, fn).to(impl_->device);
  // one image context for every chunk: the attention blocks share a scene's keys/values
  // across its samples, in encoding as in decoding
  const auto ctx = net->vae->ImageContext(images);
  const torch::Tensor gate = net->MotionGate(images);
  const torch::Tensor grid = QueryGrid(c, impl_->device);
  std::vector<float> out(tracks.size());
  for (int start = 0; start < k; start += c.sample_chunk) {
    const int n = std::min(c.sample_chunk, k - start);
    torch::Tensor px = torch::from_blob(const_cast<float*>(tracks.data()) + start * per,
                                        {n, c.frames, c.grid, c.grid, 2}, torch::kFloat32);
    torch::Tensor u = (px * (2.0 / c.resolution) - 1.0).to(impl_->device);
    const torch::Tensor z = net->vae->Encode(u, grid, ctx).first;  // the posterior mean
    torch::Tensor v = net->vae->Decode(z, grid, ctx, gate);
    torch::Tensor back = ((v + 1.0) * (0.5 * c.resolution)).to(torch::kCPU).contiguous();
    std::copy(back.data_ptr<float>(), back.data_ptr<float>() + n * per, out.begin() + start * per);
  }
  return out;
}

}  // namespace ft::model
