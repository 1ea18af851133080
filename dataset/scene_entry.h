#pragma once
// One scene as a dataset manifest lists it (docs/format.md, "dataset.json"): the one type of
// the entry, made by the generator, kept in a scene's resume record and read by every reader,
// with its one writer (ToJson) and its one parser (ParseSceneEntry).
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/json_io.h"

namespace ft::dataset {

struct SceneEntry {
  int index = 0;
  std::string id;  // SceneId(index)
  std::uint64_t seed = 0;
  int objects = 0;            // N, objects in the scene
  int placement_attempt = 0;  // whole-scene resamples needed before placement succeeded
  // rejected rollouts by fault name, in the order written (the simulator's fault order,
  // without its "none"); the generator names its fault-indexed counts when it finishes a scene
  std::vector<std::pair<std::string, int>> rejected_futures;
  std::map<std::string, std::string> sha256;  // file relative to the scene dir -> sha256

  // The sha256 of `file`, or "" when the manifest does not list it.
  std::string Sha256(const std::string& file) const;
};

// The entry as the manifest writes it: {"index", "id", "seed", "objects", "placement_attempt",
// "rejected_futures": {fault: count} in the entry's order, "files": {file: {"sha256"}} sorted}.
OrderedJson ToJson(const SceneEntry& entry);

// Parses an entry written by ToJson; placement_attempt and rejected_futures may be absent
// (0 and none). Throws ft::InputError naming `path` and the field, `where` being the entry's
// place in the file ("splits['train'].scenes[3]"), when a field is missing, of another type,
// out of range, or the id is not SceneId(index).
SceneEntry ParseSceneEntry(const OrderedJson& json, const std::filesystem::path& path,
                           const std::string& where);

}  // namespace ft::dataset
