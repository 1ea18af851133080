#pragma once
// What a split's data is, as far as a model trained on it cares (docs/forecaster.md,
// "Provenance"): the generator version that made it and the preset, engine, resolution, grid
// and clip length it was made with. A checkpoint records the identity of its training split;
// the benchmark compares it with the split it evaluates on and marks the rows that differ.
// The record is read from a checkpoint folder's config.json here, without LibTorch, for the
// benchmark and the Python package (futuretracks.trained_on).
#include <filesystem>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "dataset/checkpoint_layout.h"
#include "dataset/manifest.h"

namespace ft::dataset {

// The config.json of the checkpoint folder `checkpoint_dir`, its format and format_version
// checked. Throws ft::InputError naming the folder when there is no config.json and naming
// the file when it is not JSON or not a forecaster checkpoint's; ft::IoError when it cannot be
// read.
Json ReadCheckpointConfig(const std::filesystem::path& checkpoint_dir);

struct DataIdentity {
  std::string generator_version;  // dataset.json's generator.version ("0.3.0")
  std::string preset;             // "movi-a"
  std::string engine;             // "bullet"
  int resolution = 0;             // px (width; the frames are square)
  int grid = 0;                   // Gy = Gx
  int frames = 0;                 // T
  // false: read from a training record that predates the identity (only the version of the
  // training tool was recorded, which was then the generator's; the rest is unknown)
  bool recorded = true;

  // The identity of split `split` of `manifest`. Throws ft::InputError as Manifest::Split.
  static DataIdentity OfSplit(const Manifest& manifest, const std::string& split);
  // From a checkpoint's training record ("training" of its config.json): its
  // data.generator object, or for an older record its "version" with recorded = false.
  // Throws ft::InputError naming `where` when neither is there.
  static DataIdentity FromTrainingRecord(const Json& training, const std::string& where);
  // The identity a checkpoint folder records: FromTrainingRecord of the "training" of its
  // config.json (ReadCheckpointConfig, whose errors it throws).
  static DataIdentity OfCheckpoint(const std::filesystem::path& checkpoint_dir);

  // {"version", "preset", "engine", "resolution", "grid", "frames"}: the training record's
  // data.generator.
  OrderedJson ToJson() const;
};

// How the data a model was trained on differs from the data it is evaluated on, one phrase
// per difference ("generator 0.1.0, evaluated on 0.3.0"); empty when nothing differs. The
// preset is not compared: an out-of-distribution split differs from the training preset by
// design. Fields an older record lacks are not compared.
std::vector<std::string> TrainingDataDifferences(const DataIdentity& trained,
                                                 const DataIdentity& evaluated);

// The differences as one phrase, "; "-separated (no commas: the leaderboard's CSV cell).
std::string JoinDifferences(const std::vector<std::string>& differences);

}  // namespace ft::dataset
