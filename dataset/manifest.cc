#include "dataset/manifest.h"

#include <algorithm>
#include <map>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/version.h"
#include "sim/rollout_check.h"

namespace ft::dataset {
namespace fs = std::filesystem;

namespace {

OrderedJson RecordJson(const SceneRecord& r) {
  OrderedJson rejections = OrderedJson::object();
  for (int k = 1; k < sim::kRolloutFaultCount; ++k) {
    rejections[sim::RolloutFaultName(static_cast<sim::RolloutFault>(k))] = r.rejections[k];
  }
  OrderedJson files = OrderedJson::object();
  for (const auto& [name, sha] : r.files) files[name] = {{"sha256", sha}};
  return {{"index", r.index},           {"id", r.id},
          {"seed", r.seed},             {"objects", r.objects},
          {"placement_attempt", r.placement_attempt},
          {"rejected_futures", rejections}, {"files", files}};
}

// Totals over a split's scenes, recomputed from the scene entries on every write.
OrderedJson Statistics(const OrderedJson& scenes) {
  long long placement = 0, objects = 0;
  std::map<std::string, long long> rejected;
  for (const auto& s : scenes) {
    placement += s.at("placement_attempt").get<long long>();
    objects += s.at("objects").get<long long>();
    for (const auto& [fault, n] : s.at("rejected_futures").items()) rejected[fault] += n.get<long long>();
  }
  OrderedJson rej = OrderedJson::object();
  for (const auto& [fault, n] : rejected) rej[fault] = n;
  return {{"scenes", scenes.size()},
          {"objects", objects},
          {"scene_placement_resamples", placement},
          {"rejected_futures", rej}};
}

}  // namespace

OrderedJson ReadManifest(const fs::path& path) {
  OrderedJson m;
  try {
    m = OrderedJson::parse(ReadFile(path));
  } catch (const OrderedJson::parse_error& e) {
    throw InputError("'" + path.string() + "' is not valid JSON: " + e.what());
  }
  if (!m.is_object() || m.value("format", "") != "futuretracks-dataset" ||
      !m.contains("splits") || !m["splits"].is_object()) {
    throw InputError("'" + path.string() + "' is not a futuretracks dataset manifest "
                     "(expected an object with format \"futuretracks-dataset\" and \"splits\")");
  }
  if (m.value("format_version", 0) != kManifestFormatVersion) {
    throw InputError("'" + path.string() + "': format_version " +
                     m.value("format_version", OrderedJson(0)).dump() + " is not supported (expected " +
                     std::to_string(kManifestFormatVersion) + ")");
  }
  return m;
}

void MergeIntoManifest(const fs::path& path, const std::string& split,
                       const SplitIdentity& identity, std::vector<SceneRecord> records) {
  OrderedJson manifest;
  if (fs::exists(path)) {
    manifest = ReadManifest(path);
  } else {
    manifest = {{"format", "futuretracks-dataset"},
                {"format_version", kManifestFormatVersion},
                {"splits", OrderedJson::object()}};
  }
  manifest["generator"] = {{"name", "futuretracks"}, {"version", kVersion}, {"git_commit", kGitCommit}};

  OrderedJson& splits = manifest["splits"];
  std::map<int, OrderedJson> scenes;
  if (splits.contains(split)) {
    const OrderedJson& old = splits[split];
    const std::pair<const char*, const OrderedJson*> fields[] = {
        {"config", &identity.config}, {"preset", &identity.preset}, {"engine", &identity.engine}};
    for (const auto& [key, want] : fields) {
      if (old.value(key, OrderedJson()) != *want) {
        throw InputError("'" + path.string() + "': split '" + split + "' was generated with a different " +
                         key + "; write to a new --out or another --split");
      }
    }
    for (const auto& s : old.at("scenes")) scenes[s.at("index").get<int>()] = s;
  }
  for (const auto& r : records) scenes[r.index] = RecordJson(r);

  OrderedJson scene_list = OrderedJson::array();
  for (auto& [index, s] : scenes) scene_list.push_back(std::move(s));
  OrderedJson entry = {{"config", identity.config},
                       {"preset", identity.preset},
                       {"engine", identity.engine},
                       {"statistics", Statistics(scene_list)},
                       {"scenes", scene_list}};
  splits[split] = entry;

  // splits in name order, so the file does not depend on the order they were generated in
  OrderedJson sorted = OrderedJson::object();
  std::vector<std::string> names;
  for (const auto& [name, value] : splits.items()) names.push_back(name);
  std::sort(names.begin(), names.end());
  for (const auto& name : names) sorted[name] = splits[name];
  OrderedJson out = {{"format", manifest["format"]},
                     {"format_version", manifest["format_version"]},
                     {"generator", manifest["generator"]},
                     {"splits", sorted}};
  WriteJsonFile(path, out);
}

}  // namespace ft::dataset
