// generate-dataset: writes a futuretracks dataset (see SPEC.md section 4 and README.md).
#include <cstdio>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "dataset/generator.h"
#include "scenes/preset.h"
#include "sim/engine_registry.h"

namespace {

// "i/N" -> (i, N).
void ParseShard(const std::string& text, ft::dataset::GenerateConfig* c) {
  int i = 0, n = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &tail) != 2) {
    throw ft::InputError("--shard: expected i/N (e.g. 0/4), got '" + text + "'");
  }
  c->shard_index = i;
  c->shard_count = n;
}

int Run(int argc, char** argv) {
  CLI::App app{"generate-dataset: simulate, render and export futuretracks scenes"};
  app.set_version_flag("--version", std::string("futuretracks generate-dataset"));
  ft::dataset::GenerateConfig c;
  std::optional<int> scenes, futures;
  std::optional<std::string> frames, preset;
  std::string shard;
  bool list = false;
  app.add_option("--out", c.out, "dataset root directory (created if missing)");
  app.add_option("--split", c.split, "split name: train, eval-id, eval-ood or your own")
      ->capture_default_str();
  app.add_option("--preset", preset, "scene preset (default: movi-a; eval-ood: movi-a-ood)");
  app.add_option("--config", c.config_file, "JSON file overriding preset fields");
  app.add_option("--scenes", scenes, "number of scenes (default: train 1, eval-* 16)");
  app.add_option("--start", c.start, "index of the first scene")->capture_default_str();
  app.add_option("--futures", futures, "futures per scene (default: train 1, eval-* 64)");
  app.add_option("--engine", c.engine, "physics engine")->capture_default_str();
  app.add_option("--seed", c.seed, "dataset seed")->capture_default_str();
  app.add_option("--frames", frames, "frames kept on disk: all|first|none (default: train first, eval-* all)");
  app.add_option("--threads", c.threads, "worker threads (output is identical for any count)")
      ->capture_default_str();
  app.add_option("--shard", shard, "generate only scenes with index % N == i (i/N)");
  app.add_flag("--list", list, "list engines and presets, then exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::fprintf(stderr, "generate-dataset: error: %s (see --help)\n", e.what());
    return 2;
  }
  if (list) {
    std::cout << "engines:\n";
    for (const auto& e : ft::sim::Engines().entries()) std::cout << "  " << e.name << "  " << e.description << "\n";
    std::cout << "presets:\n";
    for (const auto& p : ft::scenes::PresetNames()) std::cout << "  " << p << "\n";
    return 0;
  }

  const ft::dataset::SplitDefaults d = ft::dataset::DefaultsForSplit(c.split);
  c.scenes = scenes.value_or(d.scenes);
  c.futures = futures.value_or(d.futures);
  c.frames = frames ? ft::dataset::FramesKeptFromName(*frames) : d.frames;
  c.preset = preset.value_or(d.preset);
  if (!shard.empty()) ParseShard(shard, &c);

  const ft::dataset::GenerateSummary s = ft::dataset::GenerateDataset(c);
  std::printf("wrote %d scene(s) of split '%s' to %s in %.2f s\nmanifest: %s\n", s.scenes_written,
              c.split.c_str(), s.split_dir.c_str(), s.seconds, s.manifest.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const ft::InputError& e) {
    std::fprintf(stderr, "generate-dataset: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "generate-dataset: error: %s\n", e.what());
    return 1;
  }
}
