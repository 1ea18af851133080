#pragma once
// Resuming generation: a rerun of a killed or finished generate-dataset command keeps every
// scene that is complete and generates only the rest, byte-identical to an uninterrupted run.
//
// A scene counts as complete when its folder holds exactly the files its manifest entry lists,
// each with the recorded sha256, and the entry was made with the run's split identity (config,
// preset, engine, generator version). Entries come from the manifest of an earlier complete
// run, or from the record (dataset::SceneRecordPath) that a run writes beside each scene it
// finished before it writes its manifest.
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "core/json_io.h"
#include "dataset/manifest.h"
#include "dataset/scene_entry.h"

namespace ft::generator {

class ResumeState {
 public:
  // Reads what an earlier run left in <out>/<split>: the entries of `manifest` (if it exists
  // and lists the split) and the scene records. `identity` is the run's own.
  ResumeState(const std::filesystem::path& out, const std::string& split,
              const std::filesystem::path& manifest, const dataset::SplitIdentity& identity);

  // The manifest entry of scene `index` when its folder is complete (checksums included).
  std::optional<dataset::SceneEntry> CompletedScene(int index) const;

  // Writes the record of a scene this run finished (after its folder is in place):
  // {"identity", "entry"}, the entry as the manifest writes it.
  void RecordScene(const dataset::SceneEntry& entry) const;

  // Removes the records of scenes [begin, end) once the manifest lists them.
  void RemoveRecords(int begin, int end) const;

 private:
  OrderedJson IdentityJson() const;

  std::filesystem::path out_;
  std::string split_;
  dataset::SplitIdentity identity_;
  std::map<int, dataset::SceneEntry> listed_;  // index -> entry of the earlier manifest
};

}  // namespace ft::generator
