#include "dataset/scene_entry.h"

#include "core/error.h"
#include "dataset/layout.h"
#include "dataset/manifest_fields.h"

namespace ft::dataset {
namespace fs = std::filesystem;

std::string SceneEntry::Sha256(const std::string& file) const {
  const auto it = sha256.find(file);
  return it == sha256.end() ? std::string() : it->second;
}

OrderedJson ToJson(const SceneEntry& e) {
  OrderedJson rejected = OrderedJson::object();
  for (const auto& [fault, count] : e.rejected_futures) rejected[fault] = count;
  OrderedJson files = OrderedJson::object();
  for (const auto& [name, sha] : e.sha256) files[name] = {{"sha256", sha}};
  return {{"index", e.index},
          {"id", e.id},
          {"seed", e.seed},
          {"objects", e.objects},
          {"placement_attempt", e.placement_attempt},
          {"rejected_futures", rejected},
          {"files", files}};
}

SceneEntry ParseSceneEntry(const OrderedJson& s, const fs::path& path, const std::string& where) {
  SceneEntry e;
  e.index = IntField(s, "index", path, where, 0);
  e.id = StringField(s, "id", path, where);
  if (e.id != SceneId(e.index)) {
    throw InputError(QuotedPath(path) + ": " + where + ".id '" + e.id +
                     "' does not match its index " + std::to_string(e.index) + " (expected '" +
                     SceneId(e.index) + "')");
  }
  e.seed = UnsignedField(s, "seed", path, where);
  e.objects = IntField(s, "objects", path, where, 0);
  // (absent from hand-written manifests)
  if (s.contains("placement_attempt")) {
    e.placement_attempt = IntField(s, "placement_attempt", path, where, 0);
  }
  if (s.contains("rejected_futures")) {
    const OrderedJson& rejected = ObjectField(s, "rejected_futures", path, where);
    for (const auto& [fault, count] : rejected.items()) {
      e.rejected_futures.emplace_back(
          fault, IntField(rejected, fault.c_str(), path, where + ".rejected_futures", 0));
    }
  }
  for (const auto& [name, file] : ObjectField(s, "files", path, where).items()) {
    e.sha256[name] = StringField(file, "sha256", path, where + ".files['" + name + "']");
  }
  return e;
}

}  // namespace ft::dataset
