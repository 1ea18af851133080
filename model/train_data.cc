#include "model/train_data.h"

#include <cmath>

#include "core/error.h"
#include "core/parallel_for.h"
#include "core/rng.h"
#include "dataset/layout.h"
#include "dataset/manifest.h"
#include "dataset/scene_files.h"
#include "model/image_encoder.h"
#include "model/motion_mask.h"

namespace ft::model {

namespace fs = std::filesystem;

namespace {

const char kWhere[] = "model::LoadTrainData(): ";

// The split's frames T, grid G and camera must be the ones the model is configured for.
void CheckSplitFits(const dataset::Manifest& manifest, const dataset::SplitEntry& s,
                    const ModelConfig& c) {
  if (s.frames == c.frames && s.grid == c.grid && s.width == c.resolution &&
      s.height == c.resolution)
    return;
  auto sizes = [](int t, int g, int w, int h) {
    return "float32 [F, " + std::to_string(t) + ", " + std::to_string(g) + ", " +
           std::to_string(g) + ", 2] of " + std::to_string(w) + "x" + std::to_string(h) +
           " px frames";
  };
  throw InputError(kWhere + std::string("split '") + s.name + "' of " + manifest.path().string() +
                   " has tracks " + sizes(s.frames, s.grid, s.width, s.height) +
                   "; the model expects " + sizes(c.frames, c.grid, c.resolution, c.resolution));
}

// An RGB frame of the split's camera, downsampled to the network's image size.
torch::Tensor ImageToUint8(const Image8& im, const ModelConfig& c) {
  torch::Tensor x = FramesToTensor({im.pixels.data()}, c.resolution, c.image_size)[0][0];
  return ((x + 1.0) * 127.5).round_().clamp_(0, 255).to(torch::kUInt8);
}

// Frame 0 of tracks [F, T, G, G, 2] (pixels) must be the configured query grid.
void CheckQueryGrid(const float* p, const ModelConfig& c, const fs::path& file) {
  const int64_t g = c.grid;
  const ft::QueryGrid grid = c.Grid();
  for (int64_t iy = 0; iy < g; ++iy)
    for (int64_t ix = 0; ix < g; ++ix) {
      const float* q = p + (iy * g + ix) * 2;
      if (std::abs(q[0] - static_cast<float>(grid.X(ix))) > 0.01f ||
          std::abs(q[1] - static_cast<float>(grid.Y(iy))) > 0.01f)
        throw InputError(kWhere + file.string() +
                         ": frame 0 is not the query grid the model is configured for");
    }
}

}  // namespace

TrainData LoadTrainData(const fs::path& root, const std::string& split, const ModelConfig& c,
                        int max_scenes, int threads) {
  const dataset::Manifest manifest = dataset::Manifest::Read(root);
  std::vector<dataset::SceneFiles> scenes = dataset::SplitScenes(manifest, split);
  if (scenes.empty())
    throw InputError(kWhere + std::string("split '") + split + "' of " + manifest.path().string() +
                     " has no scenes");
  CheckSplitFits(manifest, manifest.Split(split), c);
  if (max_scenes > 0 && static_cast<int>(scenes.size()) > max_scenes)
    scenes.erase(scenes.begin() + max_scenes, scenes.end());
  const int64_t n = static_cast<int64_t>(scenes.size());
  const int64_t t = c.frames, g = c.grid;

  // per scene: images and all futures' tracks
  std::vector<torch::Tensor> images(n), tracks(n);
  ParallelFor(n, std::max(1, threads), [&](int64_t i) {
    const dataset::SceneFiles& scene = scenes[i];
    std::vector<torch::Tensor> frames;
    for (const Image8& im : scene.ReadConditioningFrames(c.cond_frames))
      frames.push_back(ImageToUint8(im, c));
    images[i] = torch::stack(frames);
    const NpyArray a = scene.ReadTracks();
    const float* p = a.Data<float>();
    CheckQueryGrid(p, c, scene.Path(dataset::kTracksNpy));
    const int64_t futures = c.cond_frames == 2 ? 1 : a.shape[0];
    torch::Tensor x =
        torch::from_blob(const_cast<float*>(p), {futures, t, g, g, 2}, torch::kFloat32);
    tracks[i] = (x * (2.0 / c.resolution) - 1.0).clone();
  });

  TrainData data;
  for (const dataset::SceneFiles& scene : scenes) data.ids.push_back(scene.id());
  data.images = torch::stack(images).contiguous();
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
    data.displacement_std =
        count > 0 ? std::sqrt((disp.pow(2) * moving).sum().item<double>() / count) : 0.0;
  } else {
    data.displacement_std = disp.pow(2).mean().sqrt().item<double>();
  }
  if (!(data.displacement_std > 1e-6)) data.displacement_std = 1e-3;  // a motionless split
  return data;
}

std::vector<int64_t> RowRange(int64_t i, int64_t m) {
  std::vector<int64_t> rows(m);
  for (int64_t k = 0; k < m; ++k) rows[k] = i + k;
  return rows;
}

torch::Tensor RowImages(const TrainData& data, const std::vector<int64_t>& rows,
                        torch::Device device) {
  std::vector<int64_t> scenes(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) scenes[i] = data.scene_of[rows[i]];
  return data.images.index_select(0, torch::tensor(scenes))
      .to(torch::kFloat32)
      .div_(127.5)
      .sub_(1.0)
      .to(device);
}

Batch MakeBatch(const TrainData& data, int batch, std::uint64_t seed, torch::Device device,
                bool flip) {
  Rng rng(seed);
  std::vector<int64_t> rows(batch);
  for (int i = 0; i < batch; ++i) rows[i] = rng.UniformInt(0, data.Rows() - 1);
  Batch b;
  b.u = data.tracks.index_select(0, torch::tensor(rows)).to(device);
  b.images = RowImages(data, rows, device);
  if (flip) {
    std::vector<bool> mirrored(batch);
    for (int i = 0; i < batch; ++i) mirrored[i] = rng.UniformInt(0, 1) == 1;
    FlipRows(&b, mirrored);
  }
  return b;
}

void FlipRows(Batch* b, const std::vector<bool>& flip) {
  std::vector<int64_t> rows;
  for (std::size_t i = 0; i < flip.size(); ++i)
    if (flip[i]) rows.push_back(static_cast<int64_t>(i));
  if (rows.empty()) return;
  const torch::Tensor index = torch::tensor(rows).to(b->u.device());
  torch::Tensor images = b->images.index_select(0, index).flip({4});
  torch::Tensor u = b->u.index_select(0, index).flip({3});
  u.select(-1, 0).neg_();
  b->images.index_copy_(0, index, images);
  b->u.index_copy_(0, index, u);
}

}  // namespace ft::model
