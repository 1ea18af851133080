#pragma once
// A dataset split as the benchmark reads it (SPEC section 4): per scene the conditioning frame,
// the camera, the true futures' tracks and the frame-0 object of every query point.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "core/npy.h"
#include "core/png.h"
#include "scenes/scene_spec.h"

namespace ft::benchmarks {

// One scene of a split, loaded and validated.
struct EvalScene {
  std::string id;                     // "00003"
  int index = 0;                      // scene index in the split
  std::filesystem::path dir;          // <data>/<split>/<id>
  scenes::SceneSpec spec;             // scene.json
  Image8 image;                       // image.png, RGB frame 0
  std::optional<Image8> frame1;       // frames/f000/rgb_00001.png when the frames were kept
  NpyArray tracks;                    // tracks.npy, float32 [F, T, Gy, Gx, 2]
  std::vector<std::int32_t> objects;  // query_objects.npy as int32 [Gy * Gx]
  std::string fingerprint;            // sha256 of scene.json, image.png and tracks.npy from the
                                      // manifest (cache key; empty if the manifest lacks them)

  std::int64_t futures() const { return tracks.shape[0]; }
  int frames() const { return static_cast<int>(tracks.shape[1]); }
  int grid_y() const { return static_cast<int>(tracks.shape[2]); }
  int grid_x() const { return static_cast<int>(tracks.shape[3]); }
};

// A whole split.
struct EvalSplit {
  std::string name;    // "eval-id"
  std::string engine;  // the engine the data was simulated with ("bullet")
  std::string engine_version;
  std::string preset;             // "movi-a"
  std::vector<EvalScene> scenes;  // in index order
};

// Reads split `split` of the dataset at `root` (root/dataset.json must list it). Every scene
// must hold scene.json, image.png, tracks.npy (float32 [F, T, Gy, Gx, 2], T >= 16, F >= 1,
// finite) and query_objects.npy (uint8 [Gy, Gx]), with the same T and grid in every scene.
// Throws ft::InputError naming the file and what was expected.
EvalSplit LoadEvalSplit(const std::filesystem::path& root, const std::string& split);

// The split names a manifest lists, in its order.
std::vector<std::string> ManifestSplits(const std::filesystem::path& root);

}  // namespace ft::benchmarks
