#pragma once
// dataset.json: the manifest of a dataset root. It records the format version, generator
// version and git commit, and per split the fully resolved config, the engine and its
// version, every scene with its seed, rejection counts and the sha256 of every file.
// Generating more scenes of a split (another --start range) merges into the same manifest;
// a split can only be extended with the config it was made with.
#include <filesystem>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "dataset/scene_generator.h"

namespace ft::dataset {

inline constexpr int kManifestFormatVersion = 1;

// Everything that identifies how a split was made (must match to extend it).
struct SplitIdentity {
  OrderedJson config;  // OutputDefiningJson
  OrderedJson preset;  // resolved PresetConfig
  OrderedJson engine;  // {"name", "version"}
};

// Merges `records` (any order) into the manifest at `path` (created if missing) under `split`
// and writes it atomically. Throws ft::InputError if the split exists with another identity,
// naming the file and the differing field.
void MergeIntoManifest(const std::filesystem::path& path, const std::string& split,
                       const SplitIdentity& identity, std::vector<SceneRecord> records);

// Reads a manifest (ft::InputError naming the file if it is not one).
OrderedJson ReadManifest(const std::filesystem::path& path);

}  // namespace ft::dataset
