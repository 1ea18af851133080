#pragma once
// A checkpoint's samples (or its VAE's reconstructions) for every scene of a split, as the
// arrays `run-benchmark score` reads (`train-forecaster sample`, docs/forecaster.md).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

namespace ft::model {

struct SampleSplitConfig {
  std::filesystem::path checkpoint;  // folder with config.json and weights.pt
  std::filesystem::path data;        // dataset root
  std::string split = "eval-id";
  int k = 64;                  // samples per scene
  std::uint64_t seed = 0;      // scene s samples with SceneSeed(seed, split, s), as run-benchmark
  int threads = 2;             // LibTorch threads
  int max_scenes = 0;          // the first scenes only (0: all)
  bool reconstruct = false;    // the VAE round trip of the first K true futures instead
  std::filesystem::path pred;  // float32 [S, K, T, G, G, 2]
  std::filesystem::path gt;    // optional: the true futures, [S, F, T, G, G, 2]
  std::filesystem::path objects;  // optional: frame-0 object ids, uint8 [S, G, G]
};

// Writes the arrays `config` names; one line per scene to `log`. A 2-frame checkpoint reads
// frame 1 of each scene's first future. Throws ft::InputError for a missing or empty split,
// data the checkpoint does not fit, or a missing frame 1.
void SampleSplit(const SampleSplitConfig& config,
                 const std::function<void(const std::string&)>& log);

}  // namespace ft::model
