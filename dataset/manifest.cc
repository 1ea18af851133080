#include "dataset/manifest.h"

#include <algorithm>
#include <map>

#include "core/atomic_file.h"
#include "core/checksum.h"
#include "core/error.h"
#include "core/version.h"
#include "sim/rollout_check.h"

namespace ft::dataset {
namespace fs = std::filesystem;

namespace {

}  // namespace

OrderedJson SceneEntry(const SceneRecord& r) {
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

namespace {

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
                       const SplitIdentity& identity, const std::vector<OrderedJson>& entries) {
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
  for (const auto& e : entries) scenes[e.at("index").get<int>()] = e;

  OrderedJson scene_list = OrderedJson::array();
  for (auto& [index, s] : scenes) scene_list.push_back(std::move(s));
  OrderedJson entry = {{"config", identity.config},
                       {"preset", identity.preset},
                       {"engine", identity.engine},
                       {"render", identity.render},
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

int MergeShardManifests(const fs::path& dir) {
  // shard manifests in name order; each split's scenes go into dataset.json
  std::vector<fs::path> shards;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("dataset.shard-", 0) == 0 && e.path().extension() == ".json") shards.push_back(e.path());
  }
  if (ec) throw IoError("generate-dataset merge: cannot read '" + dir.string() + "': " + ec.message());
  if (shards.empty()) {
    throw InputError("generate-dataset merge: no dataset.shard-*-of-*.json manifests in '" + dir.string() + "'");
  }
  std::sort(shards.begin(), shards.end());
  for (const auto& shard : shards) {
    const OrderedJson m = ReadManifest(shard);
    for (const auto& [split, entry] : m.at("splits").items()) {
      SplitIdentity identity{entry.at("config"), entry.at("preset"), entry.at("engine"),
                             entry.value("render", OrderedJson::object())};
      std::vector<OrderedJson> scenes(entry.at("scenes").begin(), entry.at("scenes").end());
      MergeIntoManifest(dir / "dataset.json", split, identity, scenes);
    }
  }
  for (const auto& shard : shards) fs::remove(shard, ec);
  return static_cast<int>(shards.size());
}

std::vector<std::string> VerifyDataset(const fs::path& dir, long* files_checked) {
  const OrderedJson m = ReadManifest(dir / "dataset.json");
  std::vector<std::string> problems;
  long checked = 0;
  for (const auto& [split, entry] : m.at("splits").items()) {
    for (const auto& scene : entry.at("scenes")) {
      const fs::path scene_dir = dir / split / scene.at("id").get<std::string>();
      const OrderedJson& files = scene.at("files");
      for (const auto& [name, file] : files.items()) {
        const fs::path path = scene_dir / name;
        if (!fs::is_regular_file(path)) {
          problems.push_back(path.string() + ": missing");
          continue;
        }
        ++checked;
        if (Sha256File(path) != file.at("sha256").get<std::string>()) {
          problems.push_back(path.string() + ": sha256 differs from the manifest");
        }
      }
      std::error_code ec;
      for (const auto& e : fs::recursive_directory_iterator(scene_dir, ec)) {
        if (!e.is_regular_file()) continue;
        const std::string rel = fs::relative(e.path(), scene_dir).generic_string();
        if (!files.contains(rel)) problems.push_back(e.path().string() + ": not in the manifest");
      }
    }
  }
  if (files_checked != nullptr) *files_checked = checked;
  return problems;
}

}  // namespace ft::dataset
