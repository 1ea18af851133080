#pragma once
// A training split loaded into memory for the forecaster (internal to ft::model): frame 0
// (and frame 1 for 2-frame conditioning) downsampled to the network's image size, and the
// tracks of every future in normalised coordinates.
#include <torch/torch.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "model/model_config.h"

namespace ft::model {

struct TrainData {
  torch::Tensor images;               // uint8 [scenes, F, 3, S, S], F = config.cond_frames
  torch::Tensor tracks;               // float32 [rows, T, G, G, 2], u = 2 x / resolution - 1
  std::vector<std::int64_t> scene_of; // rows -> scene index into images
  std::vector<std::string> ids;       // scene ids
  double displacement_std = 0;        // RMS of u_t - u_0 over all rows, frames and points
                                      // (with a motion mask: over the moving points)

  std::int64_t Scenes() const { return images.size(0); }
  std::int64_t Rows() const { return tracks.size(0); }
};

// Loads split `split` of the dataset at `root` (SPEC section 4 layout: dataset.json, and per
// scene <split>/<id>/image.png and tracks.npy). At most `max_scenes` scenes (0: all), on
// `threads` threads. With config.cond_frames == 2 frame 1 of future 0 is read from
// <id>/frames/f000/rgb_00001.png (generate-dataset --frames all) and only future 0 is used.
// Fails fast with ft::InputError naming the file: no manifest, unknown or empty split, a
// scene whose tracks are not [F, T, G, G, 2] with the config's T and G, an image of another
// size, a frame 0 that is not the configured query grid.
TrainData LoadTrainData(const std::filesystem::path& root, const std::string& split,
                        const ModelConfig& config, int max_scenes, int threads);

}  // namespace ft::model
