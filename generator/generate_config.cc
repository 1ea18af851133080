#include "generator/generate_config.h"

#include "core/error.h"

namespace ft::generator {

SplitDefaults DefaultsForSplit(const std::string& split) {
  if (split == "eval-id") return {16, 64, dataset::FramesKept::kAll, "movi-a"};
  if (split == "eval-ood") return {16, 64, dataset::FramesKept::kAll, "movi-a-ood"};
  return {1, 1, dataset::FramesKept::kFirst, "movi-a"};
}

void Validate(const GenerateConfig& c) {
  if (c.out.empty()) throw InputError("--out: an output directory is required");
  if (c.split.empty() || c.split.size() > 64 ||
      c.split.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") != std::string::npos) {
    throw InputError("--split: expected a name of lower-case letters, digits, '-' and '_', got '" +
                     c.split + "'");
  }
  if (c.scenes < 1)
    throw InputError("--scenes: expected a count >= 1, got " + std::to_string(c.scenes));
  if (c.start < 0)
    throw InputError("--start: expected an index >= 0, got " + std::to_string(c.start));
  if (c.start > 99999 - (c.scenes - 1))
    throw InputError("--start/--scenes: scene indices must stay below 100000");
  if (c.futures < 1)
    throw InputError("--futures: expected a count >= 1, got " + std::to_string(c.futures));
  if (c.futures > 999)
    throw InputError("--futures: expected at most 999, got " + std::to_string(c.futures));
  if (c.threads < 1)
    throw InputError("--threads: expected a count >= 1, got " + std::to_string(c.threads));
  if (c.shard_count < 1 || c.shard_index < 0 || c.shard_index >= c.shard_count) {
    throw InputError("--shard: expected i/N with 0 <= i < N");
  }
  if (c.max_future_attempts < 1) throw InputError("max_future_attempts must be >= 1");
  if (c.resolution && (*c.resolution < 1 || *c.resolution > 2048)) {
    throw InputError("--resolution: expected 1..2048 px, got " + std::to_string(*c.resolution));
  }
  if (c.frames_per_future && *c.frames_per_future < 2) {
    throw InputError(
        "--frames-per-future: expected T >= 2 (frame 0 plus at least one future frame), got " +
        std::to_string(*c.frames_per_future));
  }
  if (c.frames_per_future && *c.frames_per_future > 10000) {
    throw InputError("--frames-per-future: expected at most 10000");
  }
  if (c.grid < 1)
    throw InputError("--grid: expected a grid size >= 1, got " + std::to_string(c.grid));
}

void ApplyToPreset(const GenerateConfig& c, scenes::PresetConfig* preset) {
  if (c.resolution) preset->camera.width = preset->camera.height = *c.resolution;
  if (c.frames_per_future) preset->timing.frames = *c.frames_per_future;
  if (!c.mesh_dir.empty()) preset->mesh_dir = c.mesh_dir.string();
  const int w = preset->camera.width, h = preset->camera.height;
  if (w % c.grid != 0 || h % c.grid != 0) {
    throw InputError("--grid: " + std::to_string(c.grid) + " does not divide the resolution " +
                     std::to_string(w) + "x" + std::to_string(h) +
                     " (query points sit at the centres of equal cells)");
  }
}

OrderedJson OutputDefiningJson(const GenerateConfig& c) {
  OrderedJson j = {{"split", c.split},
                   {"preset", c.preset},
                   {"futures", c.futures},
                   {"engine", c.engine},
                   {"seed", c.seed},
                   {"frames", dataset::FramesKeptName(c.frames)},
                   {"max_future_attempts", c.max_future_attempts},
                   {"grid", c.grid}};
  if (!c.outputs.IsDefault()) j["outputs"] = OutputNames(c.outputs);
  return j;
}

}  // namespace ft::generator
