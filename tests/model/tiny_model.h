#pragma once
// Shared fixtures of the model tests: a tiny architecture that runs in milliseconds and a
// synthetic dataset in the dataset layout of docs/format.md (one square per scene moving at
// constant velocity on a grey background).
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/checksum.h"
#include "core/json_io.h"
#include "core/npy.h"
#include "core/png.h"
#include "core/rng.h"
#include "dataset/layout.h"
#include "dataset/manifest.h"
#include "model/model_config.h"

namespace ft::model::testing {

// T = 4 frames, 8 x 8 grid on 32 x 32 px frames, widths 16, with a motion mask and
// the point decoder.
inline ModelConfig TinyConfig(Variant variant = Variant::kLatentFlow) {
  ModelConfig c;
  c.variant = variant;
  c.frames = 4;
  c.grid = 8;
  c.resolution = 32;
  c.image_size = 16;
  c.image_tokens = 4;
  c.cnn_width = 8;
  c.motion_mask_width = 8;
  c.point_decoder_width = 8;
  c.patch = 4;
  c.latent_channels = 4;
  c.fourier_features = 4;
  c.vae_encoder = {16, 2, 2, 2};
  c.vae_decoder = {16, 2, 2, 2};
  c.denoiser = {16, 2, 2, 2};
  c.sampling_steps = 3;
  c.displacement_scale = 0.1;
  if (variant == Variant::kLatentFlow) {
    c.latent_mean.assign(c.latent_channels, 0.0);
    c.latent_std.assign(c.latent_channels, 1.0);
  }
  return c;
}

// Writes `scenes` scenes of split `split` under `root` for config `c` (frames, grid,
// resolution, query grid), one future each, with a manifest (dataset/manifest.h) that lists
// image.png and tracks.npy. Scene i has a bright square whose points move with a velocity
// drawn from the seed; the background points stay. Throws on IO errors.
inline void WriteSyntheticDataset(const std::filesystem::path& root, const std::string& split,
                                  int scenes, const ModelConfig& c, std::uint64_t seed = 1) {
  namespace fs = std::filesystem;
  fs::create_directories(root);
  const int r = c.resolution, g = c.grid, t = c.frames;
  dataset::SplitIdentity identity;
  identity.config = {{"preset", "synthetic"}, {"frames", "first"}, {"futures", 1}, {"grid", g}};
  identity.preset = {{"timing", {{"frames", t}}}, {"camera", {{"width", r}, {"height", r}}}};
  identity.engine = {{"name", "synthetic"}, {"version", "1"}};
  identity.render = OrderedJson::object();
  std::vector<dataset::SceneEntry> entries;
  for (int i = 0; i < scenes; ++i) {
    Rng rng(DeriveSeed(seed, i));
    const std::string id = dataset::SceneId(i);
    const fs::path dir = dataset::SceneDir(root, split, id);
    fs::create_directories(dir);
    // a square of side r/2 at a random place
    const int side = r / 2;
    const int x0 = static_cast<int>(rng.UniformInt(0, r - side)),
              y0 = static_cast<int>(rng.UniformInt(0, r - side));
    const double vx = rng.Uniform(-1.5, 1.5), vy = rng.Uniform(-1.5, 1.5);
    Image8 im{r, r, 3, std::vector<std::uint8_t>(r * r * 3, 60)};
    for (int y = y0; y < y0 + side; ++y)
      for (int x = x0; x < x0 + side; ++x)
        for (int ch = 0; ch < 3; ++ch) im.pixels[(y * r + x) * 3 + ch] = ch == 0 ? 230 : 120;
    WritePng(dir / dataset::kImagePng, im);
    std::vector<float> tracks(static_cast<std::size_t>(t) * g * g * 2);
    for (int f = 0; f < t; ++f)
      for (int iy = 0; iy < g; ++iy)
        for (int ix = 0; ix < g; ++ix) {
          const double px = c.Grid().X(ix), py = c.Grid().Y(iy);
          const bool inside = px >= x0 && px < x0 + side && py >= y0 && py < y0 + side;
          float* p = &tracks[((static_cast<std::size_t>(f) * g + iy) * g + ix) * 2];
          p[0] = static_cast<float>(px + (inside ? vx * f : 0.0));
          p[1] = static_cast<float>(py + (inside ? vy * f : 0.0));
        }
    WriteNpy(dir / dataset::kTracksNpy, {1, t, g, g, 2}, tracks);
    dataset::SceneEntry entry;
    entry.index = i;
    entry.id = id;
    entry.seed = DeriveSeed(seed, i);
    entry.objects = 1;
    for (const char* f : {dataset::kImagePng, dataset::kTracksNpy})
      entry.sha256[f] = Sha256File(dir / f);
    entries.push_back(entry);
  }
  dataset::MergeIntoManifest(dataset::ManifestPath(root), split, identity, entries);
}

}  // namespace ft::model::testing
