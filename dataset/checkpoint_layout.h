#pragma once
// The files of a forecaster checkpoint folder (docs/forecaster.md, "The checkpoint folder"):
// its format name and version, and where config.json and weights.pt sit. Torch-free, so the
// benchmark, the Python package and the model read one layout.
#include <filesystem>

namespace ft::dataset {

// The format name and version in a checkpoint's config.json.
inline constexpr const char* kCheckpointFormat = "futuretracks-forecaster";
inline constexpr int kCheckpointFormatVersion = 1;
// The model config, the weights' name and checksum, and the training record.
inline constexpr const char* kCheckpointConfig = "config.json";
// The parameters and buffers (LibTorch archive); config.json's "weights" names it.
inline constexpr const char* kCheckpointWeights = "weights.pt";

inline std::filesystem::path CheckpointConfigFile(const std::filesystem::path& dir) {
  return dir / kCheckpointConfig;
}
inline std::filesystem::path CheckpointWeightsFile(const std::filesystem::path& dir) {
  return dir / kCheckpointWeights;
}

}  // namespace ft::dataset
