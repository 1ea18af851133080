#pragma once
// A training split loaded into memory for the track model (internal to ft::model): frame 0
// (and frame 1 for 2-frame conditioning) downsampled to the network's image size, and the
// tracks of every future in normalised coordinates; and the batches drawn from it.
#include <torch/torch.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "model/model_config.h"

namespace ft::model {

struct TrainData {
  torch::Tensor images;                // uint8 [scenes, F, 3, S, S], F = config.cond_frames
  torch::Tensor tracks;                // float32 [rows, T, G, G, 2], u = 2 x / resolution - 1
  std::vector<std::int64_t> scene_of;  // rows -> scene index into images
  std::vector<std::string> ids;        // scene ids
  double displacement_std = 0;         // RMS of u_t - u_0 over all rows, frames and points
                                       // (with a motion mask: over the moving points)

  std::int64_t Scenes() const { return images.size(0); }
  std::int64_t Rows() const { return tracks.size(0); }
};

// Loads split `split` of the dataset at `root` (dataset/manifest.h, dataset/scene_files.h):
// at most `max_scenes` scenes (0: all), on `threads` threads. With config.cond_frames == 2
// frame 1 of future 0 is read too (generate-dataset --frames all) and only future 0 is used.
// Fails fast with ft::InputError naming the file: no manifest, unknown or empty split, a split
// whose frames, grid or camera differ from the config's, a scene file that does not fit its
// manifest, a frame 0 that is not the configured query grid (docs/format.md).
TrainData LoadTrainData(const std::filesystem::path& root, const std::string& split,
                        const ModelConfig& config, int max_scenes, int threads);

// Rows i .. i + m - 1.
std::vector<std::int64_t> RowRange(std::int64_t i, std::int64_t m);
// The images of training rows `rows` as float [N, F, 3, S, S] in [-1, 1] on `device`.
torch::Tensor RowImages(const TrainData& data, const std::vector<std::int64_t>& rows,
                        torch::Device device);

// A batch of training rows: normalised tracks [B, T, G, G, 2] and images [B, F, 3, S, S].
struct Batch {
  torch::Tensor u, images;
};
// `batch` rows drawn uniformly (with replacement) by Rng(seed). With `flip`, each row is
// mirrored left to right with probability 1/2, drawn by the same generator (FlipRows).
Batch MakeBatch(const TrainData& data, int batch, std::uint64_t seed, torch::Device device,
                bool flip = false);
// Mirrors rows b of `batch` where flip[b] is true: images [B, F, 3, S, S] along their width,
// tracks [B, T, G, G, 2] by u_x -> -u_x (x -> W - x about the frame's centre, pixel centres at
// i + 0.5) with the grid's columns reversed, so that the mirrored frame 0 is again the query
// grid (its columns sit symmetrically about the centre: offset + stride (G - 1) = W - offset).
void FlipRows(Batch* batch, const std::vector<bool>& flip);

}  // namespace ft::model
