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
  OrderedJson render;  // {"renderer"}: recorded, not compared (a newer Mesa may extend a split)
};

// A scene's manifest entry.
OrderedJson SceneEntry(const SceneRecord& record);

// Merges scene entries (any order; a scene index already present is replaced) into the
// manifest at `path` (created if missing) under `split` and writes it atomically. Throws
// ft::InputError if the split exists with another identity, naming the file and the field.
void MergeIntoManifest(const std::filesystem::path& path, const std::string& split,
                       const SplitIdentity& identity, const std::vector<OrderedJson>& scenes);

// Reads a manifest (ft::InputError naming the file if it is not one).
OrderedJson ReadManifest(const std::filesystem::path& path);

// `generate-dataset merge DIR`: folds every DIR/dataset.shard-I-of-N.json into
// DIR/dataset.json (the result is byte-identical to an unsharded run) and removes the shard
// manifests. Returns the number of shard manifests merged; ft::InputError if there are none
// or their splits disagree.
int MergeShardManifests(const std::filesystem::path& dir);

// `generate-dataset verify DIR`: checks every file listed in DIR/dataset.json against its
// sha256 and that each scene directory holds no unlisted file. Returns one line per problem
// (empty when the dataset is intact); `files_checked` receives the number of files read.
std::vector<std::string> VerifyDataset(const std::filesystem::path& dir, long* files_checked);

}  // namespace ft::dataset
