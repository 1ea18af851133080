#include "dataset/manifest.h"

#include <algorithm>
#include <map>
#include <mutex>

#include "core/atomic_file.h"
#include "core/checksum.h"
#include "core/error.h"
#include "core/parallel_for.h"
#include "core/progress.h"
#include "core/version.h"
#include "core/writer_lock.h"
#include "dataset/layout.h"

namespace ft::dataset {
namespace fs = std::filesystem;

namespace {

std::string Quote(const fs::path& p) { return "'" + p.string() + "'"; }

// A required field of `object` (`where` names it in errors), of the JSON type `is`.
template <typename Check>
const OrderedJson& Field(const OrderedJson& object, const char* key, Check is, const char* type,
                         const fs::path& path, const std::string& where) {
  if (!object.is_object() || !object.contains(key) || !is(object[key])) {
    throw InputError(Quote(path) + ": " + where + "." + key + " must be " + type);
  }
  return object[key];
}

int IntField(const OrderedJson& object, const char* key, const fs::path& path,
             const std::string& where, int min) {
  const OrderedJson& v = Field(
      object, key, [](const OrderedJson& j) { return j.is_number_integer(); }, "an integer", path,
      where);
  const long long x = v.get<long long>();
  if (x < min || x > 1000000000) {
    throw InputError(Quote(path) + ": " + where + "." + key + " = " + std::to_string(x) +
                     " is out of range (expected " + std::to_string(min) + " .. 1e9)");
  }
  return static_cast<int>(x);
}

std::string StringField(const OrderedJson& object, const char* key, const fs::path& path,
                        const std::string& where) {
  return Field(
             object, key, [](const OrderedJson& j) { return j.is_string(); }, "a string", path,
             where)
      .get<std::string>();
}

const OrderedJson& ObjectField(const OrderedJson& object, const char* key, const fs::path& path,
                               const std::string& where) {
  return Field(
      object, key, [](const OrderedJson& j) { return j.is_object(); }, "an object", path, where);
}

SceneEntry ParseScene(const OrderedJson& s, const fs::path& path, const std::string& where) {
  SceneEntry e;
  e.index = IntField(s, "index", path, where, 0);
  e.id = StringField(s, "id", path, where);
  if (e.id != SceneId(e.index)) {
    throw InputError(Quote(path) + ": " + where + ".id '" + e.id + "' does not match its index " +
                     std::to_string(e.index) + " (expected '" + SceneId(e.index) + "')");
  }
  e.seed = Field(
               s, "seed", [](const OrderedJson& j) { return j.is_number_unsigned(); },
               "an unsigned integer", path, where)
               .get<std::uint64_t>();
  e.objects = IntField(s, "objects", path, where, 0);
  for (const auto& [name, file] : ObjectField(s, "files", path, where).items()) {
    e.sha256[name] = StringField(file, "sha256", path, where + ".files['" + name + "']");
  }
  return e;
}

}  // namespace

bool SplitEntry::has_output(const std::string& name) const {
  return std::find(outputs.begin(), outputs.end(), name) != outputs.end();
}

namespace {

SplitEntry ParseSplit(const std::string& name, const OrderedJson& entry, const fs::path& path) {
  const std::string where = "splits['" + name + "']";
  // a split is a folder of the root: a name that leaves it would point the readers elsewhere
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos) {
    throw InputError(Quote(path) + ": " + where +
                     " is not a split name (expected a folder name "
                     "of the dataset root, without '/')");
  }
  SplitEntry s;
  s.name = name;
  s.config = ObjectField(entry, "config", path, where);
  s.preset_config = ObjectField(entry, "preset", path, where);
  s.engine_json = ObjectField(entry, "engine", path, where);
  s.preset = StringField(s.config, "preset", path, where + ".config");
  s.frames_kept = StringField(s.config, "frames", path, where + ".config");
  if (s.config.contains("outputs")) {
    const OrderedJson& outputs = Field(
        s.config, "outputs",
        [](const OrderedJson& j) {
          if (!j.is_array()) return false;
          for (const auto& name : j) {
            if (!name.is_string()) return false;
          }
          return true;
        },
        "an array of output names", path, where + ".config");
    s.outputs = outputs.get<std::vector<std::string>>();
  }
  s.futures = IntField(s.config, "futures", path, where + ".config", 1);
  s.grid = IntField(s.config, "grid", path, where + ".config", 1);
  s.engine = StringField(s.engine_json, "name", path, where + ".engine");
  s.engine_version = StringField(s.engine_json, "version", path, where + ".engine");
  const OrderedJson& timing = ObjectField(s.preset_config, "timing", path, where + ".preset");
  s.frames = IntField(timing, "frames", path, where + ".preset.timing", 2);
  const OrderedJson& camera = ObjectField(s.preset_config, "camera", path, where + ".preset");
  s.width = IntField(camera, "width", path, where + ".preset.camera", 1);
  s.height = IntField(camera, "height", path, where + ".preset.camera", 1);
  const OrderedJson& scenes = Field(
      entry, "scenes", [](const OrderedJson& j) { return j.is_array(); }, "an array", path, where);
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    s.scenes.push_back(ParseScene(scenes[i], path, where + ".scenes[" + std::to_string(i) + "]"));
  }
  return s;
}

OrderedJson ReadManifestJson(const fs::path& path) {
  OrderedJson m = ParseOrderedJson(ReadFile(path), path.string());
  // (typed looks: value() would throw nlohmann's own error for a field of another type)
  const auto field = [&m](const char* key) {
    return m.is_object() && m.contains(key) ? m[key] : OrderedJson();
  };
  if (field("format") != "futuretracks-dataset" || !field("splits").is_object()) {
    throw InputError("'" + path.string() +
                     "' is not a futuretracks dataset manifest "
                     "(expected an object with format \"futuretracks-dataset\" and \"splits\")");
  }
  if (field("format_version") != kManifestFormatVersion) {
    throw InputError("'" + path.string() + "': format_version " + field("format_version").dump() +
                     " is not supported (expected " + std::to_string(kManifestFormatVersion) + ")");
  }
  return m;
}

// Throws unless `manifest` (read from `path`) was made by the generator version of `identity`.
void CheckGeneratorVersion(const OrderedJson& manifest, const fs::path& path,
                           const SplitIdentity& identity) {
  const OrderedJson none;
  const OrderedJson& had = manifest.contains("generator") && manifest["generator"].is_object()
                               ? manifest["generator"].value("version", none)
                               : none;
  const OrderedJson& want = identity.generator.at("version");
  if (had != want) {
    throw InputError("'" + path.string() + "': generator.version is " +
                     (had.is_string() ? had.get<std::string>() : had.dump()) +
                     ", but the scenes to add are made by futuretracks " + want.get<std::string>() +
                     " (a dataset holds the outputs of one generator version, and they change "
                     "between versions); write them to a new --out");
  }
}

// Throws unless the manifest entry `old` of `split` was made with `identity`.
void CheckIdentity(const OrderedJson& old, const fs::path& path, const std::string& split,
                   const SplitIdentity& identity) {
  const std::pair<const char*, const OrderedJson*> fields[] = {
      {"config", &identity.config}, {"preset", &identity.preset}, {"engine", &identity.engine}};
  for (const auto& [key, want] : fields) {
    if (old.value(key, OrderedJson()) != *want) {
      throw InputError("'" + path.string() + "': split '" + split +
                       "' was generated with a different " + key +
                       "; write to a new --out or another --split");
    }
  }
}

// Totals over a split's scenes, recomputed from the scene entries on every write.
OrderedJson Statistics(const OrderedJson& scenes) {
  long long placement = 0, objects = 0;
  std::map<std::string, long long> rejected;
  for (const auto& s : scenes) {
    placement += s.at("placement_attempt").get<long long>();
    objects += s.at("objects").get<long long>();
    for (const auto& [fault, n] : s.at("rejected_futures").items())
      rejected[fault] += n.get<long long>();
  }
  OrderedJson rej = OrderedJson::object();
  for (const auto& [fault, n] : rejected) rej[fault] = n;
  return {{"scenes", scenes.size()},
          {"objects", objects},
          {"scene_placement_resamples", placement},
          {"rejected_futures", rej}};
}

}  // namespace

OrderedJson ThisGenerator() {
  return {{"name", "futuretracks"}, {"version", kVersion}, {"git_commit", kGitCommit}};
}

std::string SceneEntry::Sha256(const std::string& file) const {
  const auto it = sha256.find(file);
  return it == sha256.end() ? std::string() : it->second;
}

namespace {

// The manifests pinned while ManifestSnapshot instances live, by absolute root.
struct Snapshots {
  std::mutex mu;
  int scopes = 0;
  std::map<std::string, Manifest> pinned;
};

Snapshots& TheSnapshots() {
  static Snapshots* snapshots = new Snapshots;  // never destroyed: no order at exit
  return *snapshots;
}

}  // namespace

ManifestSnapshot::ManifestSnapshot() {
  Snapshots& s = TheSnapshots();
  const std::lock_guard<std::mutex> lock(s.mu);
  ++s.scopes;
}

ManifestSnapshot::~ManifestSnapshot() {
  Snapshots& s = TheSnapshots();
  const std::lock_guard<std::mutex> lock(s.mu);
  if (--s.scopes == 0) s.pinned.clear();
}

Manifest Manifest::Read(const fs::path& root) {
  Snapshots& s = TheSnapshots();
  const std::lock_guard<std::mutex> lock(s.mu);
  if (s.scopes == 0) return ReadFile(ManifestPath(root));
  const std::string key = (fs::absolute(root) / "").lexically_normal().string();
  if (const auto it = s.pinned.find(key); it != s.pinned.end()) return it->second;
  Manifest m = ReadFile(ManifestPath(root));
  s.pinned.emplace(key, m);
  return m;
}

Manifest Manifest::ReadFile(const fs::path& path) {
  if (!fs::is_regular_file(path)) {
    throw InputError(Quote(path) + " not found (not a dataset root; run generate-dataset first)");
  }
  Manifest m;
  m.path_ = path;
  m.json_ = ReadManifestJson(path);
  for (const auto& [name, entry] : m.json_["splits"].items()) {
    m.splits_.push_back(ParseSplit(name, entry, path));
  }
  return m;
}

std::vector<std::string> Manifest::SplitNames() const {
  std::vector<std::string> names;
  for (const SplitEntry& s : splits_) names.push_back(s.name);
  return names;
}

bool Manifest::HasSplit(const std::string& name) const {
  for (const SplitEntry& s : splits_) {
    if (s.name == name) return true;
  }
  return false;
}

const SplitEntry& Manifest::Split(const std::string& name) const {
  std::string names;
  for (const SplitEntry& s : splits_) {
    if (s.name == name) return s;
    names += (names.empty() ? "" : ", ") + s.name;
  }
  throw InputError(Quote(path_) + ": no split '" + name +
                   "' (the dataset has: " + (names.empty() ? "none" : names) + ")");
}

void CheckSplitIdentity(const fs::path& path, const std::string& split,
                        const SplitIdentity& identity) {
  if (!fs::exists(path)) return;
  const OrderedJson manifest = ReadManifestJson(path);
  CheckGeneratorVersion(manifest, path, identity);
  if (manifest["splits"].contains(split)) {
    CheckIdentity(manifest["splits"][split], path, split, identity);
  }
}

namespace {

// The manifest at `path`, or a new one without splits when there is none.
OrderedJson ReadOrNewManifest(const fs::path& path) {
  if (fs::exists(path)) return ReadManifestJson(path);
  return {{"format", "futuretracks-dataset"},
          {"format_version", kManifestFormatVersion},
          {"splits", OrderedJson::object()}};
}

// Folds scene entries into `manifest` (in memory) as MergeIntoManifest describes, checking the
// generator version against the manifest's unless it is a new one; `path` names the file in
// errors.
void FoldIntoManifest(OrderedJson* manifest, bool is_new, const fs::path& path,
                      const std::string& split, const SplitIdentity& identity,
                      const std::vector<OrderedJson>& entries) {
  if (!is_new) CheckGeneratorVersion(*manifest, path, identity);
  (*manifest)["generator"] = identity.generator;

  OrderedJson& splits = (*manifest)["splits"];
  std::map<int, OrderedJson> scenes;
  if (splits.contains(split)) {
    const OrderedJson& old = splits[split];
    CheckIdentity(old, path, split, identity);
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
  OrderedJson out = {{"format", (*manifest)["format"]},
                     {"format_version", (*manifest)["format_version"]},
                     {"generator", (*manifest)["generator"]},
                     {"splits", sorted}};
  *manifest = std::move(out);
}

// Writes a manifest in one atomic step, removing what a killed earlier writer left.
void WriteManifest(const fs::path& path, const OrderedJson& manifest) {
  RemoveTemporarySiblings(path);
  WriteJsonFile(path, manifest);
}

}  // namespace

void MergeIntoManifest(const fs::path& path, const std::string& split,
                       const SplitIdentity& identity, const std::vector<OrderedJson>& entries) {
  const bool is_new = !fs::exists(path);
  OrderedJson manifest = ReadOrNewManifest(path);
  FoldIntoManifest(&manifest, is_new, path, split, identity, entries);
  WriteManifest(path, manifest);
}

int MergeShardManifests(const fs::path& dir) {
  const WriterLock lock(dir, {}, "");  // the whole root: no shard writer at work, no merge
  // shard manifests in name order; each split's scenes go into dataset.json
  std::vector<fs::path> shards;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (IsShardManifestName(name)) shards.push_back(e.path());
  }
  if (ec)
    throw IoError("generate-dataset merge: cannot read '" + dir.string() + "': " + ec.message());
  if (shards.empty() && fs::is_regular_file(ManifestPath(dir))) {
    return 0;  // merged before (a rerun of an interrupted merge that had finished its work)
  }
  if (shards.empty()) {
    throw InputError("generate-dataset merge: no dataset.shard-*-of-*.json manifests in '" +
                     dir.string() + "'");
  }
  std::sort(shards.begin(), shards.end());
  // every shard's generator version first: one that differs refuses the merge before any of
  // it is written
  std::vector<OrderedJson> manifests;
  for (const auto& shard : shards) {
    manifests.push_back(ReadManifestJson(shard));
    const OrderedJson& m = manifests.back();
    if (!m.contains("generator") || !m["generator"].is_object() ||
        !m["generator"].contains("version") || !m["generator"]["version"].is_string()) {
      throw InputError("'" + shard.string() +
                       "': generator.version: expected the version string of the "
                       "futuretracks that made the shard");
    }
    // the first shard against the dataset it joins, the others against the first
    const SplitIdentity made_by{{}, {}, {}, {}, m["generator"]};
    if (manifests.size() > 1) {
      CheckGeneratorVersion(manifests.front(), shards.front(), made_by);
    } else if (fs::exists(ManifestPath(dir))) {
      CheckGeneratorVersion(ReadManifestJson(ManifestPath(dir)), ManifestPath(dir), made_by);
    }
  }
  // every shard folded in memory, then dataset.json written once: a reader sees the manifest
  // before the merge or after it, never one with some of the shards
  bool is_new = !fs::exists(ManifestPath(dir));
  OrderedJson merged = ReadOrNewManifest(ManifestPath(dir));
  for (const OrderedJson& m : manifests) {
    for (const auto& [split, entry] : m.at("splits").items()) {
      SplitIdentity identity{entry.at("config"), entry.at("preset"), entry.at("engine"),
                             entry.value("render", OrderedJson::object()), m.at("generator")};
      std::vector<OrderedJson> scenes(entry.at("scenes").begin(), entry.at("scenes").end());
      FoldIntoManifest(&merged, is_new, ManifestPath(dir), split, identity, scenes);
      is_new = false;
    }
  }
  WriteManifest(ManifestPath(dir), merged);
  for (const auto& shard : shards) fs::remove(shard, ec);
  return static_cast<int>(shards.size());
}

std::vector<std::string> CheckSceneFolder(const fs::path& dir, const OrderedJson& files,
                                          long* files_checked) {
  std::vector<std::string> problems;
  for (const auto& [name, file] : files.items()) {
    const fs::path path = dir / name;
    if (!fs::is_regular_file(path)) {
      problems.push_back(path.string() + ": missing");
      continue;
    }
    if (files_checked != nullptr) ++*files_checked;
    if (!file.is_object() || !file.contains("sha256") || !file["sha256"].is_string() ||
        Sha256File(path) != file["sha256"].get<std::string>()) {
      problems.push_back(path.string() + ": sha256 differs from the manifest");
    }
  }
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    if (e.is_directory()) continue;
    if (!e.is_regular_file()) {
      problems.push_back(e.path().string() + ": not a regular file");
      continue;
    }
    const std::string rel = e.path().lexically_relative(dir).generic_string();
    if (!files.contains(rel)) problems.push_back(e.path().string() + ": not in the manifest");
  }
  if (ec) problems.push_back(dir.string() + ": cannot be read: " + ec.message());
  return problems;
}

std::vector<std::string> VerifySplit(const Manifest& manifest, const std::string& split,
                                     int threads, Progress* progress, long* files_checked) {
  const SplitEntry& entry = manifest.Split(split);  // names the splits there are, if not this
  const OrderedJson& scenes = manifest.json().at("splits").at(split).at("scenes");
  const std::int64_t n = static_cast<std::int64_t>(scenes.size());
  std::vector<std::vector<std::string>> problems(static_cast<std::size_t>(n));
  std::vector<long> checked(static_cast<std::size_t>(n), 0);
  ParallelFor(n, threads, [&](std::int64_t i) {
    const OrderedJson& scene = scenes[static_cast<std::size_t>(i)];
    const fs::path dir = SceneDir(manifest.root(), entry.name, scene.at("id").get<std::string>());
    problems[static_cast<std::size_t>(i)] =
        CheckSceneFolder(dir, scene.at("files"), &checked[static_cast<std::size_t>(i)]);
    if (progress != nullptr) progress->Advance();
  });
  std::vector<std::string> all;
  for (auto& scene_problems : problems) {
    for (std::string& p : scene_problems) all.push_back(std::move(p));
  }
  if (files_checked != nullptr) {
    *files_checked = 0;
    for (long c : checked) *files_checked += c;
  }
  return all;
}

std::vector<std::string> VerifyDataset(const fs::path& dir, long* files_checked) {
  const OrderedJson m = ReadManifestJson(ManifestPath(dir));
  std::vector<std::string> problems;
  long checked = 0;
  for (const auto& [split, entry] : m.at("splits").items()) {
    for (const auto& scene : entry.at("scenes")) {
      const fs::path scene_dir = SceneDir(dir, split, scene.at("id").get<std::string>());
      for (std::string& p : CheckSceneFolder(scene_dir, scene.at("files"), &checked)) {
        problems.push_back(std::move(p));
      }
    }
  }
  if (files_checked != nullptr) *files_checked = checked;
  return problems;
}

}  // namespace ft::dataset
