#pragma once
// generate-dataset: scenes -> sim -> (render) -> files, on worker threads, with a manifest.
// The output never depends on the thread count or on how scene ranges are split between runs.
#include <filesystem>

#include "generator/generate_config.h"

namespace ft::generator {

struct GenerateSummary {
  int scenes_written = 0;
  std::filesystem::path split_dir;
  std::filesystem::path manifest;
  double seconds = 0.0;
};

// Runs a whole generation. Throws ft::InputError on bad configuration (before writing
// anything) and ft::IoError if the output cannot be written; scene directories appear only
// when complete, and the manifest is rewritten atomically at the end.
GenerateSummary GenerateDataset(const GenerateConfig& config);

}  // namespace ft::generator
