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
#include "dataset/manifest_fields.h"

namespace ft::dataset {
namespace fs = std::filesystem;

bool SplitEntry::has_output(const std::string& name) const {
  return std::find(outputs.begin(), outputs.end(), name) != outputs.end();
}

namespace {

bool IsArrayOfStrings(const OrderedJson& j) {
  if (!j.is_array()) return false;
  for (const auto& name : j) {
    if (!name.is_string()) return false;
  }
  return true;
}

SplitEntry ParseSplit(const std::string& name, const OrderedJson& entry, const fs::path& path) {
  const std::string where = "splits['" + name + "']";
  // a split is a folder of the root: a name that leaves it would point the readers elsewhere
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos) {
    throw InputError(QuotedPath(path) + ": " + where +
                     " is not a split name (expected a folder name "
                     "of the dataset root, without '/')");
  }
  SplitEntry s;
  s.name = name;
  s.config = ObjectField(entry, "config", path, where);
  s.preset_config = ObjectField(entry, "preset", path, where);
  s.engine_json = ObjectField(entry, "engine", path, where);
  s.preset = StringField(s.config, "preset", path, where + ".config");
  s.frames_kept = FramesKeptFromName(StringField(s.config, "frames", path, where + ".config"),
                                     QuotedPath(path) + ": " + where + ".config.frames");
  if (s.config.contains("outputs")) {
    s.outputs = RequiredField(s.config, "outputs", &IsArrayOfStrings, "an array of output names",
                              path, where + ".config")
                    .get<std::vector<std::string>>();
  }
  s.futures = IntField(s.config, "futures", path, where + ".config", 1);
  s.grid = IntField(s.config, "grid", path, where + ".config", 1);
  s.engine = StringField(s.engine_json, "name", path, where + ".engine");
  s.engine_version = StringField(s.engine_json, "version", path, where + ".engine");
  // render: recorded, not compared; absent from hand-written manifests
  if (entry.contains("render")) {
    s.render_json = ObjectField(entry, "render", path, where);
    if (s.render_json.contains("renderer")) {
      s.renderer = StringField(s.render_json, "renderer", path, where + ".render");
    }
  }
  const OrderedJson& timing = ObjectField(s.preset_config, "timing", path, where + ".preset");
  s.frames = IntField(timing, "frames", path, where + ".preset.timing", 2);
  const OrderedJson& camera = ObjectField(s.preset_config, "camera", path, where + ".preset");
  s.width = IntField(camera, "width", path, where + ".preset.camera", 1);
  s.height = IntField(camera, "height", path, where + ".preset.camera", 1);
  const OrderedJson& scenes = RequiredField(
      entry, "scenes", [](const OrderedJson& j) { return j.is_array(); }, "an array", path, where);
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    s.scenes.push_back(
        ParseSceneEntry(scenes[i], path, where + ".scenes[" + std::to_string(i) + "]"));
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

}  // namespace

OrderedJson ThisGenerator() {
  return {{"name", "futuretracks"}, {"version", kVersion}, {"git_commit", kGitCommit}};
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
    throw InputError(QuotedPath(path) +
                     " not found (not a dataset root; run generate-dataset first)");
  }
  Manifest m;
  m.path_ = path;
  const OrderedJson json = ReadManifestJson(path);
  if (json.contains("generator")) {
    if (!json["generator"].is_object()) {
      throw InputError(QuotedPath(path) + ": generator must be an object");
    }
    m.generator_ = json["generator"];
    if (m.generator_.contains("version")) {
      m.generator_version_ = StringField(m.generator_, "version", path, "generator");
    }
  }
  for (const auto& [name, entry] : json["splits"].items()) {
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
  throw InputError(QuotedPath(path_) + ": no split '" + name +
                   "' (the dataset has: " + (names.empty() ? "none" : names) + ")");
}

namespace {

// Throws unless the manifest at `path`, which records generator version `had` ("" when it
// records none), was made by the generator version of `identity`.
void CheckGeneratorVersion(const std::string& had, const fs::path& path,
                           const SplitIdentity& identity) {
  const std::string want = identity.generator.at("version").get<std::string>();
  if (had != want) {
    throw InputError("'" + path.string() + "': generator.version is " +
                     (had.empty() ? std::string("not recorded") : had) +
                     ", but the scenes to add are made by futuretracks " + want +
                     " (a dataset holds the outputs of one generator version, and they change "
                     "between versions); write them to a new --out");
  }
}

// The identity split `s` of a manifest recording `generator` was made with.
SplitIdentity IdentityOf(const SplitEntry& s, const OrderedJson& generator) {
  return {s.config, s.preset_config, s.engine_json, s.render_json, generator};
}

// Throws unless `split` of the manifest at `path`, made with `old`, was made with `identity`.
void CheckIdentity(const SplitIdentity& old, const fs::path& path, const std::string& split,
                   const SplitIdentity& identity) {
  const std::pair<const char*, bool> fields[] = {{"config", old.config == identity.config},
                                                 {"preset", old.preset == identity.preset},
                                                 {"engine", old.engine == identity.engine}};
  for (const auto& [key, same] : fields) {
    if (!same) {
      throw InputError("'" + path.string() + "': split '" + split +
                       "' was generated with a different " + key +
                       "; write to a new --out or another --split");
    }
  }
}

// Totals over a split's scenes, recomputed from the scene entries on every write.
OrderedJson Statistics(const std::map<int, SceneEntry>& scenes) {
  long long placement = 0, objects = 0;
  std::map<std::string, long long> rejected;
  for (const auto& [index, s] : scenes) {
    placement += s.placement_attempt;
    objects += s.objects;
    for (const auto& [fault, n] : s.rejected_futures) rejected[fault] += n;
  }
  OrderedJson rej = OrderedJson::object();
  for (const auto& [fault, n] : rejected) rej[fault] = n;
  return {{"scenes", scenes.size()},
          {"objects", objects},
          {"scene_placement_resamples", placement},
          {"rejected_futures", rej}};
}

// A manifest being written: its generator and, by name, each split's identity and scenes.
struct ManifestDraft {
  struct Split {
    SplitIdentity identity;            // its generator is the draft's
    std::map<int, SceneEntry> scenes;  // by index
  };
  bool is_new = true;  // no manifest was there: no generator version to check against
  OrderedJson generator = OrderedJson::object();
  std::map<std::string, Split> splits;  // in name order, as written
};

// The manifest at `path`, or a new one without splits when there is none.
ManifestDraft ReadOrNewManifest(const fs::path& path) {
  ManifestDraft draft;
  if (!fs::exists(path)) return draft;
  const Manifest m = Manifest::ReadFile(path);
  draft.is_new = false;
  draft.generator = m.generator();
  for (const std::string& name : m.SplitNames()) {
    const SplitEntry& s = m.Split(name);
    ManifestDraft::Split& split = draft.splits[name];
    split.identity = IdentityOf(s, m.generator());
    for (const SceneEntry& e : s.scenes) split.scenes[e.index] = e;
  }
  return draft;
}

// Folds scene entries into `draft` as MergeIntoManifest describes, checking the generator
// version against the draft's unless it is a new one; `path` names the file in errors.
void FoldIntoManifest(ManifestDraft* draft, const fs::path& path, const std::string& split,
                      const SplitIdentity& identity, const std::vector<SceneEntry>& entries) {
  if (!draft->is_new) {
    CheckGeneratorVersion(draft->generator.value("version", std::string()), path, identity);
  }
  if (const auto it = draft->splits.find(split); it != draft->splits.end()) {
    CheckIdentity(it->second.identity, path, split, identity);
  }
  draft->is_new = false;
  draft->generator = identity.generator;
  ManifestDraft::Split& s = draft->splits[split];
  s.identity = identity;
  for (const SceneEntry& e : entries) s.scenes[e.index] = e;
}

// Writes `draft` in one atomic step, removing what a killed earlier writer left.
void WriteManifest(const fs::path& path, const ManifestDraft& draft) {
  OrderedJson splits = OrderedJson::object();
  for (const auto& [name, s] : draft.splits) {
    OrderedJson scenes = OrderedJson::array();
    for (const auto& [index, e] : s.scenes) scenes.push_back(ToJson(e));
    splits[name] = {{"config", s.identity.config},        {"preset", s.identity.preset},
                    {"engine", s.identity.engine},        {"render", s.identity.render},
                    {"statistics", Statistics(s.scenes)}, {"scenes", scenes}};
  }
  const OrderedJson manifest = {{"format", "futuretracks-dataset"},
                                {"format_version", kManifestFormatVersion},
                                {"generator", draft.generator},
                                {"splits", splits}};
  RemoveTemporarySiblings(path);
  WriteJsonFile(path, manifest);
}

}  // namespace

void CheckSplitIdentity(const fs::path& path, const std::string& split,
                        const SplitIdentity& identity) {
  if (!fs::exists(path)) return;
  const Manifest m = Manifest::ReadFile(path);
  CheckGeneratorVersion(m.generator_version(), path, identity);
  if (m.HasSplit(split)) {
    CheckIdentity(IdentityOf(m.Split(split), m.generator()), path, split, identity);
  }
}

void MergeIntoManifest(const fs::path& path, const std::string& split,
                       const SplitIdentity& identity, const std::vector<SceneEntry>& entries) {
  ManifestDraft manifest = ReadOrNewManifest(path);
  FoldIntoManifest(&manifest, path, split, identity, entries);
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
  std::vector<Manifest> manifests;
  for (const auto& shard : shards) {
    manifests.push_back(Manifest::ReadFile(shard));
    const Manifest& m = manifests.back();
    if (m.generator_version().empty()) {
      throw InputError("'" + shard.string() +
                       "': generator.version: expected the version string of the "
                       "futuretracks that made the shard");
    }
    // the first shard against the dataset it joins, the others against the first
    const SplitIdentity made_by{{}, {}, {}, {}, m.generator()};
    if (manifests.size() > 1) {
      CheckGeneratorVersion(manifests.front().generator_version(), shards.front(), made_by);
    } else if (fs::exists(ManifestPath(dir))) {
      CheckGeneratorVersion(Manifest::ReadFile(ManifestPath(dir)).generator_version(),
                            ManifestPath(dir), made_by);
    }
  }
  // every shard folded in memory, then dataset.json written once: a reader sees the manifest
  // before the merge or after it, never one with some of the shards
  ManifestDraft merged = ReadOrNewManifest(ManifestPath(dir));
  for (const Manifest& m : manifests) {
    for (const std::string& name : m.SplitNames()) {
      const SplitEntry& s = m.Split(name);
      FoldIntoManifest(&merged, ManifestPath(dir), name, IdentityOf(s, m.generator()), s.scenes);
    }
  }
  WriteManifest(ManifestPath(dir), merged);
  for (const auto& shard : shards) fs::remove(shard, ec);
  return static_cast<int>(shards.size());
}

std::vector<std::string> CheckSceneFolder(const fs::path& dir,
                                          const std::map<std::string, std::string>& sha256,
                                          long* files_checked) {
  std::vector<std::string> problems;
  for (const auto& [name, sha] : sha256) {
    const fs::path path = dir / name;
    if (!fs::is_regular_file(path)) {
      problems.push_back(path.string() + ": missing");
      continue;
    }
    if (files_checked != nullptr) ++*files_checked;
    if (Sha256File(path) != sha) {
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
    if (sha256.count(rel) == 0) problems.push_back(e.path().string() + ": not in the manifest");
  }
  if (ec) problems.push_back(dir.string() + ": cannot be read: " + ec.message());
  return problems;
}

std::vector<std::string> VerifySplit(const Manifest& manifest, const std::string& split,
                                     int threads, Progress* progress, long* files_checked) {
  const SplitEntry& entry = manifest.Split(split);  // names the splits there are, if not this
  const std::vector<SceneEntry>& scenes = entry.scenes;
  const std::int64_t n = static_cast<std::int64_t>(scenes.size());
  std::vector<std::vector<std::string>> problems(static_cast<std::size_t>(n));
  std::vector<long> checked(static_cast<std::size_t>(n), 0);
  ParallelFor(n, threads, [&](std::int64_t i) {
    const SceneEntry& scene = scenes[static_cast<std::size_t>(i)];
    const fs::path dir = SceneDir(manifest.root(), entry.name, scene.id);
    problems[static_cast<std::size_t>(i)] =
        CheckSceneFolder(dir, scene.sha256, &checked[static_cast<std::size_t>(i)]);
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
  const Manifest m = Manifest::ReadFile(ManifestPath(dir));
  std::vector<std::string> problems;
  long checked = 0;
  for (const std::string& split : m.SplitNames()) {
    for (const SceneEntry& scene : m.Split(split).scenes) {
      const fs::path scene_dir = SceneDir(dir, split, scene.id);
      for (std::string& p : CheckSceneFolder(scene_dir, scene.sha256, &checked)) {
        problems.push_back(std::move(p));
      }
    }
  }
  if (files_checked != nullptr) *files_checked = checked;
  return problems;
}

}  // namespace ft::dataset
