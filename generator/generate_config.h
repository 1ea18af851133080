#pragma once
// What `generate-dataset` is asked to do, as a plain struct with in-class defaults.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "core/json_io.h"
#include "dataset/frames_kept.h"
#include "generator/outputs.h"
#include "scenes/preset.h"

namespace ft::generator {

struct GenerateConfig {
  std::filesystem::path out;    // dataset root (created if missing)
  std::string split = "train";  // split name: [a-z0-9_-]+
  std::string preset = "movi-a";
  std::filesystem::path config_file;  // optional JSON overrides of the preset
  int scenes = 1;                     // number of scenes to generate
  int start = 0;                      // index of the first scene (for subsets and shards)
  int futures = 1;                    // futures per scene
  std::string engine = "bullet";
  std::uint64_t seed = 0;                                    // dataset seed
  dataset::FramesKept frames = dataset::FramesKept::kFirst;  // which frames go to disk
  Outputs outputs;                // --outputs: rgb,mask (the kept frames' PNGs) by default
  int threads = 1;                // worker threads (never changes the output)
  int shard_index = 0;            // this process generates scenes i with i % shard_count
  int shard_count = 1;            //   == shard_index
  int max_future_attempts = 100;  // rejected rollouts tolerated per future
  // rendering and tracks; unset optionals keep the preset's (or config file's) values
  std::optional<int> resolution;         // image width = height (px), 1..2048
  std::optional<int> frames_per_future;  // T >= 2
  int grid = 32;                         // query grid Gx = Gy; must divide the resolution
  std::filesystem::path mesh_dir;        // mesh files joining the preset's shape pool (--mesh-dir)
};

// Split-dependent defaults of the optional flags (docs/generator.md): train: 1 future, frames
// first; eval-id / eval-ood: 16 scenes x 64 futures, frames all (eval-ood on movi-a-ood).
struct SplitDefaults {
  int scenes;
  int futures;
  dataset::FramesKept frames;
  std::string preset;
};
SplitDefaults DefaultsForSplit(const std::string& split);

// Checks every field; throws ft::InputError naming the flag and what was expected.
void Validate(const GenerateConfig& config);

// Applies the flags that override preset fields (resolution, frames per future) and checks
// that the grid divides the resulting resolution; throws ft::InputError naming the flag.
void ApplyToPreset(const GenerateConfig& config, scenes::PresetConfig* preset);

// The fields that determine the output (threads and shards do not), for the manifest. The
// outputs list is recorded only when it is not the default rgb,mask: a default dataset's
// manifest has no "outputs" field.
OrderedJson OutputDefiningJson(const GenerateConfig& config);

}  // namespace ft::generator
