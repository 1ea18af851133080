#pragma once
// dataset.json, the manifest of a dataset root (docs/format.md): the format version, the
// generator's version and git commit, and per split the resolved config, the engine and its
// version, every scene with its seed, rejection counts and the sha256 of every file.
//
// Read side: Manifest::Read parses and checks the file once into typed split and scene
// entries (dataset/scene_entry.h), through which everything reads a manifest. Write side:
// MergeIntoManifest adds scene entries (another --start range of the same split, or a shard),
// MergeShardManifests joins shard manifests, VerifyDataset re-checks files.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "dataset/frames_kept.h"
#include "dataset/scene_entry.h"

namespace ft {
class Progress;
}  // namespace ft

namespace ft::dataset {

inline constexpr int kManifestFormatVersion = 1;

// One split as the manifest lists it, with the sizes every scene's arrays must have.
struct SplitEntry {
  std::string name;                             // "eval-id"
  std::string preset;                           // config.preset ("movi-a")
  std::string engine;                           // engine.name ("bullet")
  std::string engine_version;                   // engine.version
  FramesKept frames_kept = FramesKept::kFirst;  // config.frames
  std::string renderer;  // render.renderer: the OpenGL renderer that drew it ("" if not recorded)
  // config.outputs: of rgb, mask, depth, flow, events; {rgb, mask} when the field is absent
  std::vector<std::string> outputs = {"rgb", "mask"};
  int futures = 0;     // F, config.futures
  int frames = 0;      // T, preset.timing.frames (frame 0 included)
  int grid = 0;        // Gy = Gx, config.grid
  int width = 0;       // preset.camera.width, px
  int height = 0;      // preset.camera.height, px
  OrderedJson config;  // the split's entries as written, for identity checks
  OrderedJson preset_config;
  OrderedJson engine_json;
  OrderedJson render_json = OrderedJson::object();  // "render" as written ({} when absent)
  std::vector<SceneEntry> scenes;                   // in index order

  // Whether every frame's PNGs were kept (frames/fFFF/..., frames "all").
  bool has_frames() const { return frames_kept == FramesKept::kAll; }
  // Whether config.outputs lists `name` ("depth", "flow", "events", ...).
  bool has_output(const std::string& name) const;
};

class Manifest {
 public:
  // Reads ROOT/dataset.json (the one first read while a ManifestSnapshot lives). Throws
  // ft::InputError naming the file and the field when it is missing, not JSON, not a
  // futuretracks manifest, of another format version or malformed.
  static Manifest Read(const std::filesystem::path& root);
  // Reads a manifest file by path (a shard manifest, for example).
  static Manifest ReadFile(const std::filesystem::path& path);

  const std::filesystem::path& path() const { return path_; }
  // The dataset root (the manifest's folder).
  std::filesystem::path root() const { return path_.parent_path(); }
  // "generator" as recorded ({"name", "version", "git_commit"}, in the file's key order); an
  // empty object when the manifest has none.
  const OrderedJson& generator() const { return generator_; }
  // generator.version, "" when not recorded.
  const std::string& generator_version() const { return generator_version_; }

  // Split names in the manifest's order (sorted by name, as written).
  std::vector<std::string> SplitNames() const;
  bool HasSplit(const std::string& name) const;
  // A split; ft::InputError naming the file and the splits it has when there is none.
  const SplitEntry& Split(const std::string& name) const;

 private:
  std::filesystem::path path_;
  OrderedJson generator_ = OrderedJson::object();
  std::string generator_version_;
  std::vector<SplitEntry> splits_;
};

// One state per command: while an instance lives, Manifest::Read returns for each root the
// manifest as this process first read it in that time, so a command that reads a dataset in
// several places (run-benchmark: the runner, the nearest-neighbour train index, the report;
// train-forecaster: the tool and the training data) sees one state of a dataset that another
// process extends meanwhile. The manifest is replaced in one rename and the scenes it lists are
// not rewritten, so every scene read through it is the one it lists. Instances nest; the tools'
// mains make one. Thread-safe.
class ManifestSnapshot {
 public:
  ManifestSnapshot();
  ~ManifestSnapshot();
  ManifestSnapshot(const ManifestSnapshot&) = delete;
  ManifestSnapshot& operator=(const ManifestSnapshot&) = delete;
};

// dataset.json's "generator" for this build: {"name", "version", "git_commit"}.
OrderedJson ThisGenerator();

// Everything that identifies how a split was made (must match to extend it).
struct SplitIdentity {
  OrderedJson config;  // the generator's output-defining config
  OrderedJson preset;  // resolved preset config
  OrderedJson engine;  // {"name", "version"}
  OrderedJson render;  // {"renderer"}: recorded, not compared (a newer Mesa may extend a split)
  // The generator that makes the scenes, as dataset.json's "generator" records it. A dataset
  // holds the outputs of one generator version (the version changes whenever the outputs
  // do): its version must match the manifest's; the commit is recorded, not compared.
  OrderedJson generator = ThisGenerator();
};

// Throws ft::InputError, as MergeIntoManifest would, when the manifest at `path` was made by
// another generator version or lists `split` with another identity (nothing to check when it
// does not exist). Run before generating, so a refused extension touches no scene.
void CheckSplitIdentity(const std::filesystem::path& path, const std::string& split,
                        const SplitIdentity& identity);

// Merges scene entries (any order; an index already present is replaced) into the manifest at
// `path` (created if missing) under `split` and writes it atomically; its "generator" becomes
// `identity.generator`. Throws ft::InputError if the manifest was made by another generator version
// or the split exists with another identity, naming the file and the field.
void MergeIntoManifest(const std::filesystem::path& path, const std::string& split,
                       const SplitIdentity& identity, const std::vector<SceneEntry>& scenes);

// `generate-dataset merge DIR`: folds every DIR/dataset.shard-I-of-N.json into
// DIR/dataset.json (the result is byte-identical to an unsharded run) and removes the shard
// manifests. Returns the number of shard manifests merged: 0 when there are none left and
// DIR/dataset.json exists (merged before, so a rerun of a killed merge is safe);
// ft::InputError when there is neither, or when their splits disagree; ft::IoError when another
// process writes DIR (it holds the whole root's lock, core/writer_lock.h).
int MergeShardManifests(const std::filesystem::path& dir);

// Checks one scene folder against its manifest entry's files (SceneEntry::sha256, relative
// path -> sha256): every listed file present with its sha256, no unlisted file, nothing but
// files and folders. Returns one line per problem (empty when the folder matches);
// `files_checked`, if given, is incremented for every file read.
std::vector<std::string> CheckSceneFolder(const std::filesystem::path& dir,
                                          const std::map<std::string, std::string>& sha256,
                                          long* files_checked = nullptr);

// VerifyDataset's checks for the scenes of one split of `manifest` (the state it was read in),
// on up to `threads` threads (ResolveThreads): one line per problem, in scene order. `progress`,
// if given, advances by one per scene; `files_checked`, if given, receives the files read.
// ft::InputError naming the file when the manifest lacks the split.
std::vector<std::string> VerifySplit(const Manifest& manifest, const std::string& split,
                                     int threads, Progress* progress = nullptr,
                                     long* files_checked = nullptr);

// `generate-dataset verify DIR`: checks every file listed in DIR/dataset.json against its
// sha256 and that each scene directory holds no unlisted file. Returns one line per problem
// (empty when the dataset is intact); `files_checked` receives the number of files read.
std::vector<std::string> VerifyDataset(const std::filesystem::path& dir, long* files_checked);

}  // namespace ft::dataset
