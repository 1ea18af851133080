#include "generator/resume.h"

#include <set>

#include "core/atomic_file.h"
#include "core/checksum.h"
#include "core/error.h"
#include "dataset/layout.h"

namespace ft::generator {
namespace fs = std::filesystem;

namespace {

// Whether `dir` holds exactly the files of `entry` with their sha256.
bool FolderMatches(const fs::path& dir, const OrderedJson& entry) {
  if (!entry.contains("files") || !entry["files"].is_object() || !fs::is_directory(dir)) {
    return false;
  }
  const OrderedJson& files = entry["files"];
  std::set<std::string> seen;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    if (e.is_directory()) continue;
    const std::string rel = fs::relative(e.path(), dir).generic_string();
    if (!e.is_regular_file() || !files.contains(rel)) return false;
    seen.insert(rel);
  }
  if (ec || seen.size() != files.size()) return false;
  for (const auto& [name, file] : files.items()) {
    if (!file.is_object() || !file.contains("sha256") ||
        Sha256File(dir / name) != file["sha256"].get<std::string>()) {
      return false;
    }
  }
  return true;
}

}  // namespace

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
  return {{"config", identity_.config}, {"preset", identity_.preset}, {"engine", identity_.engine}};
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
      const OrderedJson r = OrderedJson::parse(ReadFile(record));
      if (r.value("identity", OrderedJson()) != IdentityJson()) return std::nullopt;
      entry = r.at("entry");
    } catch (const std::exception&) {
      return std::nullopt;  // a damaged record: the scene is generated again
    }
  }
  if (entry->value("index", -1) != index || !FolderMatches(dir, *entry)) return std::nullopt;
  return entry;
}

void ResumeState::RecordScene(const OrderedJson& entry) const {
  const std::string id = entry.at("id").get<std::string>();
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
