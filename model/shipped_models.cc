#include "model/shipped_models.h"

#include "core/data_dir.h"
#include "core/error.h"

namespace ft::model {

namespace {

// "a forecaster model conditioned on frames 0 and 1 (cond_frames 2)"
std::string Describe(Variant variant, int cond_frames) {
  return std::string("a ") + VariantName(variant) + " model conditioned on " +
         (cond_frames == 2 ? "frames 0 and 1" : "frame 0") + " (cond_frames " +
         std::to_string(cond_frames) + ")";
}

}  // namespace

const std::vector<ShippedModel>& ShippedModels() {
  // the one list of shipped checkpoints, sorted by name
  static const std::vector<ShippedModel> models = {
      {"forecaster", Variant::kLatentFlow, 1},
      {"forecaster-2f", Variant::kLatentFlow, 2},
      {"raw-flow", Variant::kRawFlow, 1},
      {"regression", Variant::kRegression, 1},
  };
  return models;
}

const ShippedModel& FindShippedModel(const std::string& name) {
  std::string valid;
  for (const ShippedModel& m : ShippedModels()) {
    if (m.name == name) return m;
    valid += (valid.empty() ? "" : ", ") + m.name;
  }
  throw InputError("unknown shipped checkpoint '" + name + "' (valid: " + valid + ")");
}

std::filesystem::path ShippedCheckpoint(const std::string& name) {
  return SharedDataDir() / "checkpoints" / FindShippedModel(name).name;
}

void CheckShippedModel(const ShippedModel& expected, const ModelConfig& config,
                       const std::filesystem::path& checkpoint) {
  if (config.variant == expected.variant && config.cond_frames == expected.cond_frames) return;
  std::string how;
  if (config.variant == expected.variant) {
    how = "; train one with train-forecaster --cond-frames " + std::to_string(expected.cond_frames);
  }
  throw InputError("checkpoint '" + checkpoint.string() + "' holds " +
                   Describe(config.variant, config.cond_frames) + "; '" + expected.name +
                   "' needs " + Describe(expected.variant, expected.cond_frames) + how);
}

}  // namespace ft::model
