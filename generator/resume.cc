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
  const OrderedJson m = dataset::Manifest::ReadFile(manifest).json();
  if (!m["splits"].contains(split)) return;
  for (const OrderedJson& s : m["splits"][split]["scenes"]) listed_[s.at("index").get<int>()] = s;
}

OrderedJson ResumeState::IdentityJson() const {
  return {{"config", identity_.config},
          {"preset", identity_.preset},
          {"engine", identity_.engine},
          {"generator_version", identity_.generator.at("version")}};
}

std::optional<OrderedJson> ResumeState::CompletedScene(int index) const {
  const std::string id = dataset::SceneId(index);
  const fs::path dir = dataset::SceneDir(out_, split_, id);
  std::optional<OrderedJson> entry;
  if (const auto it = listed_.find(index); it != listed_.end()) {
    entry = it->second;
  } else {
    const fs::path record = dataset::SceneRecordPath(out_, split_, id);
    if (!fs::is_regular_file(record)) return std::nullopt;
    try {
      const OrderedJson r = ParseOrderedJson(ReadFile(record), record.string());
      if (r.value("identity", OrderedJson()) != IdentityJson()) return std::nullopt;
      entry = r.at("entry");
    } catch (const std::exception&) {
      return std::nullopt;  // a damaged record: the scene is generated again
    }
  }
  if (entry->value("index", -1) != index || !entry->contains("files") ||
      !(*entry)["files"].is_object() || !fs::is_directory(dir) ||
      !dataset::CheckSceneFolder(dir, (*entry)["files"]).empty()) {
    return std::nullopt;
  }
  return entry;
}

void ResumeState::RecordScene(const OrderedJson& entry) const {
  const std::string id = entry.at("id").get<std::string>();
  RemoveTemporarySiblings(dataset::SceneRecordPath(out_, split_, id));  // from a killed run
  WriteJsonFile(dataset::SceneRecordPath(out_, split_, id),
                OrderedJson{{"identity", IdentityJson()}, {"entry", entry}});
}

void ResumeState::RemoveRecords(int begin, int end) const {
  std::error_code ec;
  for (int i = begin; i < end; ++i) {
    fs::remove(dataset::SceneRecordPath(out_, split_, dataset::SceneId(i)), ec);
  }
}

}  // namespace ft::generator
