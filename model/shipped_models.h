#pragma once
// The checkpoints shipped with futuretracks (model/checkpoints/, installed to
// <share>/futuretracks/checkpoints/): one folder per benchmark method, named after the method,
// each holding the model listed here for that name. The list is written out once
// (shipped_models.cc).
#include <filesystem>
#include <string>
#include <vector>

#include "model/model_config.h"

namespace ft::model {

// What a shipped name stands for.
struct ShippedModel {
  std::string name;  // the folder and the benchmark method: "forecaster-2f"
  Variant variant = Variant::kLatentFlow;
  int cond_frames = 1;  // conditioning frames: 1 (frame 0) or 2 (frames 0 and 1)
};

// Every shipped name, sorted: forecaster, forecaster-2f, raw-flow, regression.
const std::vector<ShippedModel>& ShippedModels();

// The entry of `name`; ft::InputError listing the shipped names for any other.
const ShippedModel& FindShippedModel(const std::string& name);

// The folder of the shipped checkpoint `name`: SharedDataDir() / "checkpoints" / name
// (core/data_dir.h). ft::InputError for a name that is not shipped (listing the names),
// ft::IoError when no shared data folder exists. The folder itself need not exist.
std::filesystem::path ShippedCheckpoint(const std::string& name);

// Throws ft::InputError naming `checkpoint` unless `config` (the model config loaded from it)
// is the model `expected` stands for: the same variant and conditioning frames.
void CheckShippedModel(const ShippedModel& expected, const ModelConfig& config,
                       const std::filesystem::path& checkpoint);

}  // namespace ft::model
