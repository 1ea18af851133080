#pragma once
// Generation of one scene directory: sample the scene, roll out its futures, (render,) and
// write every file into a staging directory that is renamed into place only when complete.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "dataset/generate_config.h"
#include "scenes/preset.h"
#include "sim/engine.h"
#include "sim/rollout_check.h"

namespace ft::dataset {

// What the manifest records about a finished scene.
struct SceneRecord {
  int index = 0;
  std::string id;                           // "%05d" of index
  std::uint64_t seed = 0;
  int objects = 0;
  int placement_attempt = 0;                // whole-scene resamples during placement
  std::array<int, sim::kRolloutFaultCount> rejections{};  // rejected futures by fault
  std::map<std::string, std::string> files;  // path relative to the scene dir -> sha256
};

// Per-thread state: one engine (and, with rendering, one renderer) reused across scenes.
class SceneWorker {
 public:
  SceneWorker(const GenerateConfig& config, const scenes::PresetConfig& preset);

  // Generates scene `index` into <out>/<split>/<id>/ and returns its record.
  SceneRecord Generate(int index);

  const sim::Engine& engine() const { return *engine_; }

 private:
  const GenerateConfig& config_;
  const scenes::PresetConfig& preset_;
  std::unique_ptr<sim::Engine> engine_;
};

// "%05d".
std::string SceneId(int index);

}  // namespace ft::dataset
