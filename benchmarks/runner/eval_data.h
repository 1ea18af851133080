#pragma once
// A dataset split as the benchmark reads it (docs/format.md, through ft::dataset): per scene
// the conditioning frame, the camera, the true futures' tracks and the frame-0 object of
// every query point.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/npy.h"
#include "core/png.h"
#include "dataset/manifest.h"
#include "scenes/scene_spec.h"

namespace ft::benchmarks {

// One scene of a split, loaded and validated.
struct EvalScene {
  std::string id;                     // "00003"
  int index = 0;                      // scene index in the split
  scenes::SceneSpec spec;             // scene.json
  Image8 image;                       // image.png, RGB frame 0
  std::optional<Image8> frame1;       // frame 1 of future 0, when asked for and kept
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
  std::string preset;       // "movi-a"
  std::string frames_kept;  // the manifest's config.frames: "all" | "first" | "none"
  // whether every scene has frame 1 of future 0 (frames/f000/rgb_00001.png): frames kept "all"
  // with the rgb output
  bool keeps_frame1 = false;
  std::vector<EvalScene> scenes;  // in index order
};

// Reads split `split` of the dataset `manifest` describes. The files' dtypes and shapes are
// checked by ft::dataset against the manifest (one T and grid per split); the benchmark adds
// T >= 16, a grid of at least 4 x 4, at least two FVMD clips per scene (F * (T - 15) >= 2),
// a scene.json whose timing and camera agree with the arrays, and at least one scene.
// `with_frame1`: also load frame 1 of future 0 when the split keeps it (keeps_frame1; a scene
// missing it is an error). Throws ft::InputError naming the file and what was expected.
EvalSplit LoadEvalSplit(const dataset::Manifest& manifest, const std::string& split,
                        bool with_frame1);

}  // namespace ft::benchmarks
