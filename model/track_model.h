#pragma once
// The track model's inference API (docs/forecaster.md): load a checkpoint folder, draw K
// futures of a scene from its frame 0. No LibTorch type appears here, so callers (the
// benchmark registry) need not include or link it directly.
//
//   auto f = ft::model::TrackModel::Load(ShippedCheckpoint("forecaster"));
//   f.CheckCompatible(/*frames=*/24, /*grid_y=*/32, /*grid_x=*/32, /*resolution=*/256);
//   std::vector<float> tracks = f.Sample(frame0, /*k=*/64, /*seed=*/7);  // [K, T, Gy, Gx, 2]
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/png.h"
#include "dataset/data_identity.h"
#include "model/model_config.h"
#include "model/shipped_models.h"  // ShippedCheckpoint(name), the folders to Load()

namespace ft::model {

// Sets LibTorch's intra-op thread count (0: leave LibTorch's default).
void SetNumThreads(int threads);

class TrackModel {
 public:
  // Loads a checkpoint folder (config.json + weights.pt). `device`: "cpu", "cuda", "cuda:1"...
  // Throws ft::InputError naming the folder if it is missing, corrupted or inconsistent, and
  // if the device is not available in this LibTorch build.
  static TrackModel Load(const std::filesystem::path& checkpoint_dir,
                         const std::string& device = "cpu");

  TrackModel(TrackModel&&) noexcept;
  TrackModel& operator=(TrackModel&&) noexcept;
  ~TrackModel();
  TrackModel(const TrackModel&) = delete;
  TrackModel& operator=(const TrackModel&) = delete;

  const ModelConfig& config() const;
  Variant variant() const { return config().variant; }
  int frames() const { return config().frames; }
  int grid() const { return config().grid; }
  int resolution() const { return config().resolution; }
  // Conditioning frames the model was trained with (1: frame 0; 2: frames 0 and 1).
  int cond_frames() const { return config().cond_frames; }
  std::int64_t NumParameters() const;
  // The checkpoint's training record (command, data, steps, losses) as JSON text.
  std::string TrainingRecord() const;
  // What its training split was (generator version, preset, engine, resolution, grid, T), from
  // the record (dataset/data_identity.h; recorded = false for a record older than that).
  dataset::DataIdentity TrainedOn() const;

  // Writes this model as a checkpoint folder (atomically), keeping its training record.
  void Save(const std::filesystem::path& checkpoint_dir) const;

  // Throws ft::InputError ("checkpoint <dir> was trained for T=24, grid 32x32, 256 px; the
  // data has ...") unless the data matches what the checkpoint was trained for.
  void CheckCompatible(int frames, int grid_y, int grid_x, int resolution) const;

  // K futures of the scene whose frame 0 is `frame0` (RGB, resolution x resolution).
  // Returns float [K, T, Gy, Gx, 2] pixel coordinates (x, y), frame 0 = the query grid as
  // the model reproduces it. Sample k depends only on (seed, k) and the input (its noise is
  // drawn from DeriveSeed(seed, k)); a fixed seed gives identical output on the same build and
  // thread count. Deterministic variants (regression) return K copies of one prediction.
  std::vector<float> Sample(const Image8& frame0, int k, std::uint64_t seed) const;
  // Same with the first cond_frames() frames of a future (frames[0] = frame 0).
  std::vector<float> Sample(const std::vector<Image8>& frames, int k, std::uint64_t seed) const;

  // The trajectory VAE's round trip of K given futures (the latent-flow variant only): each
  // future `tracks` [K, T, Gy, Gx, 2] (pixels) is encoded to its posterior mean and decoded, gated
  // by the motion mask as in Sample(). What sampling could give at best with this decoder: the tool
  // behind `train-forecaster sample --reconstruct`. Throws ft::InputError for another variant or a
  // size that does not fit the checkpoint.
  std::vector<float> Reconstruct(const std::vector<Image8>& frames,
                                 const std::vector<float>& tracks, int k) const;

 private:
  struct Impl;
  explicit TrackModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace ft::model
