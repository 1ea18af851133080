#include "model/train_data.h"

#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "core/json_io.h"
#include "core/npy.h"
#include "core/png.h"
#include "model/image_encoder.h"
#include "model/motion_mask.h"

namespace ft::model {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> SceneIds(const fs::path& root, const std::string& split) {
  const fs::path manifest = root / "dataset.json";
  if (!fs::is_regular_file(manifest))
    throw InputError("model::LoadTrainData(): " + manifest.string() +
                     " not found (not a dataset root; run generate-dataset first)");
  const Json j = ReadJsonFile(manifest);
  if (!j.contains("splits") || !j["splits"].is_object())
    throw InputError("model::LoadTrainData(): " + manifest.string() + " has no 'splits'");
  if (!j["splits"].contains(split)) {
    std::string names;
    for (auto it = j["splits"].begin(); it != j["splits"].end(); ++it)
      names += (names.empty() ? "" : ", ") + it.key();
    throw InputError("model::LoadTrainData(): " + manifest.string() + " has no split '" + split +
                     "' (it has: " + (names.empty() ? "none" : names) + ")");
  }
  const Json& scenes = j["splits"][split].value("scenes", Json::array());
  std::vector<std::string> ids;
  for (const Json& s : scenes)
    if (s.is_object() && s.contains("id") && s["id"].is_string()) ids.push_back(s["id"]);
  if (ids.empty())
    throw InputError("model::LoadTrainData(): split '" + split + "' of " + manifest.string() +
                     " has no scenes");
  return ids;
}

torch::Tensor ImageToUint8(const Image8& im, const ModelConfig& c, const fs::path& path) {
  if (im.channels != 3 || im.width != c.resolution || im.height != c.resolution)
    throw InputError("model::LoadTrainData(): " + path.string() + " is " +
                     std::to_string(im.width) + "x" + std::to_string(im.height) + "x" +
                     std::to_string(im.channels) + ", the model expects RGB " +
                     std::to_string(c.resolution) + "x" + std::to_string(c.resolution));
  torch::Tensor x = FramesToTensor({im.pixels.data()}, c.resolution, c.image_size)[0][0];
  return ((x + 1.0) * 127.5).round_().clamp_(0, 255).to(torch::kUInt8);
}

}  // namespace

TrainData LoadTrainData(const fs::path& root, const std::string& split, const ModelConfig& c,
                        int max_scenes, int threads) {
  std::vector<std::string> ids = SceneIds(root, split);
  if (max_scenes > 0 && static_cast<int>(ids.size()) > max_scenes) ids.resize(max_scenes);
  const int64_t n = static_cast<int64_t>(ids.size());
  const int64_t t = c.frames, g = c.grid, s = c.image_size;

  // per scene: images and all futures' tracks (future counts may differ between scenes)
  std::vector<torch::Tensor> images(n), tracks(n);
  const float offset = static_cast<float>(c.grid_offset), stride = static_cast<float>(c.grid_stride);
  std::atomic<int64_t> next{0};
  std::mutex mu;
  std::exception_ptr error;
  auto work = [&]() {
    for (int64_t i = next++; i < n; i = next++) {
      try {
        const fs::path dir = root / split / ids[i];
        std::vector<torch::Tensor> frames{ImageToUint8(ReadPng(dir / "image.png"), c, dir / "image.png")};
        if (c.cond_frames == 2) {
          const fs::path f1 = dir / "frames" / "f000" / "rgb_00001.png";
          if (!fs::is_regular_file(f1))
            throw InputError("model::LoadTrainData(): 2-frame conditioning needs " + f1.string() +
                             " (generate the split with --frames all)");
          frames.push_back(ImageToUint8(ReadPng(f1), c, f1));
        }
        images[i] = torch::stack(frames);
        const fs::path tp = dir / "tracks.npy";
        const NpyArray a = ReadNpy(tp);
        if (a.dtype != DType::kFloat32 || a.shape.size() != 5 || a.shape[0] < 1 ||
            a.shape[1] != t || a.shape[2] != g || a.shape[3] != g || a.shape[4] != 2)
          throw InputError("model::LoadTrainData(): " + tp.string() + " is " +
                           DTypeName(a.dtype) + " " + ShapeToString(a.shape) +
                           ", the model expects float32 [F, " + std::to_string(t) + ", " +
                           std::to_string(g) + ", " + std::to_string(g) + ", 2]");
        const float* p = a.Data<float>();
        // frame 0 must be the configured query grid
        for (int64_t iy = 0; iy < g; ++iy)
          for (int64_t ix = 0; ix < g; ++ix) {
            const float* q = p + (iy * g + ix) * 2;
            if (std::abs(q[0] - (offset + stride * ix)) > 0.01f ||
                std::abs(q[1] - (offset + stride * iy)) > 0.01f)
              throw InputError("model::LoadTrainData(): " + tp.string() +
                               ": frame 0 is not the query grid the model is configured for");
          }
        int64_t futures = c.cond_frames == 2 ? 1 : a.shape[0];
        torch::Tensor x = torch::from_blob(const_cast<float*>(p), {futures, t, g, g, 2},
                                           torch::kFloat32);
        tracks[i] = (x * (2.0 / c.resolution) - 1.0).clone();
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < std::max(1, threads); ++k) pool.emplace_back(work);
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);

  TrainData data;
  data.ids = ids;
  data.images = torch::stack(images).contiguous();
  (void)s;
  for (int64_t i = 0; i < n; ++i)
    for (int64_t f = 0; f < tracks[i].size(0); ++f) data.scene_of.push_back(i);
  data.tracks = torch::cat(tracks).contiguous();
  tracks.clear();
  // the scale of the generated displacements: their RMS over all points, or, with a motion
  // mask (which makes the static points exactly static), over the points that move
  torch::Tensor disp = data.tracks - data.tracks.narrow(1, 0, 1);
  if (c.motion_mask_width > 0) {
    torch::Tensor moving = MovingPoints(data.tracks).unsqueeze(1).unsqueeze(-1);
    const double count = moving.sum().item<double>() * t * 2;
    data.displacement_std = count > 0 ? std::sqrt((disp.pow(2) * moving).sum().item<double>() / count)
                                      : 0.0;
  } else {
    data.displacement_std = disp.pow(2).mean().sqrt().item<double>();
  }
  if (!(data.displacement_std > 1e-6)) data.displacement_std = 1e-3;  // a motionless split
  return data;
}

}  // namespace ft::model
