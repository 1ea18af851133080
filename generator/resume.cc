#include "generator/resume.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "dataset/layout.h"

namespace ft::generator {
namespace fs = std::filesystem;

ResumeState::ResumeState(const fs::path& out, const std::string& split, const fs::path& manifest,
                         const dataset::SplitIdentity& identity)
    : out_(out), split_(split), identity_(identity) {
  // the earlier manifest's identity was checked by the caller (dataset::CheckSplitIdentity)
  if (!fs::is_regular_file(manifest)) return;
  const dataset::Manifest m = dataset::Manifest::ReadFile(manifest);
  if (!m.HasSplit(split)) return;
  for (const dataset::SceneEntry& s : m.Split(split).scenes) listed_[s.index] = s;
}

OrderedJson ResumeState::IdentityJson() const {
  return {{"config", identity_.config},
          {"preset", identity_.preset},
          {"engine", identity_.engine},
          {"generator_version", identity_.generator.at("version")}};
}

std::optional<dataset::SceneEntry> ResumeState::CompletedScene(int index) const {
  const std::string id = dataset::SceneId(index);
  const fs::path dir = dataset::SceneDir(out_, split_, id);
  std::optional<dataset::SceneEntry> entry;
  if (const auto it = listed_.find(index); it != listed_.end()) {
    entry = it->second;
  } else {
    const fs::path record = dataset::SceneRecordPath(out_, split_, id);
    if (!fs::is_regular_file(record)) return std::nullopt;
    try {
      const OrderedJson r = ParseOrderedJson(ReadFile(record), record.string());
      if (r.value("identity", OrderedJson()) != IdentityJson()) return std::nullopt;
      entry = dataset::ParseSceneEntry(r.at("entry"), record, "entry");
    } catch (const std::exception&) {
      return std::nullopt;  // a damaged record: the scene is generated again
    }
  }
  if (entry->index != index || !fs::is_directory(dir) ||
      !dataset::CheckSceneFolder(dir, entry->sha256).empty()) {
    return std::nullopt;
  }
  return entry;
}

void ResumeState::RecordScene(const dataset::SceneEntry& entry) const {
  const fs::path record = dataset::SceneRecordPath(out_, split_, entry.id);
  RemoveTemporarySiblings(record);  // from a killed run
  WriteJsonFile(record,
                OrderedJson{{"identity", IdentityJson()}, {"entry", dataset::ToJson(entry)}});
}

void ResumeState::RemoveRecords(int begin, int end) const {
  std::error_code ec;
  for (int i = begin; i < end; ++i) {
    fs::remove(dataset::SceneRecordPath(out_, split_, dataset::SceneId(i)), ec);
  }
}

}  // namespace ft::generator
