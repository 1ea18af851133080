#include "viewer/viewer.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parallel_for.h"
#include "core/progress.h"
#include "core/writer_lock.h"
#include "dataset/layout.h"
#include "dataset/manifest.h"
#include "dataset/scene_files.h"
#include "viewer/scene_data.h"
#include "viewer/track_codec.h"
#include "viewer/viewer_layout.h"
#include "viewer/viewer_page.h"

namespace ft::viewer {
namespace fs = std::filesystem;

namespace {

// `path` with its symbolic links resolved as far as it exists, else absolute and normal.
fs::path Resolved(const fs::path& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(path, ec);
  return ec ? fs::absolute(path).lexically_normal() : p;
}

// Whether `path` is `dir` or lies inside it (both Resolved).
bool Within(const fs::path& path, const fs::path& dir) {
  const fs::path rel = path.lexically_relative(dir);
  return !rel.empty() && *rel.begin() != "..";
}

// The viewer folder must be a folder of its own, outside the data: the dataset root's lock
// belongs to its writers, and a split folder holds only scenes.
void CheckOutsideTheData(const dataset::Manifest& manifest, const fs::path& out) {
  const fs::path root = Resolved(manifest.root());
  const fs::path dir = Resolved(out);
  if (dir == root) {
    throw InputError("--out: '" + out.string() + "' is the dataset root; the viewer needs a " +
                     "folder of its own (by default " +
                     dataset::DefaultViewerDir(manifest.root(), "<split>").string() + ")");
  }
  for (const std::string& split : manifest.SplitNames()) {
    if (Within(dir, Resolved(dataset::SplitDir(manifest.root(), split)))) {
      throw InputError("--out: '" + out.string() + "' lies in the folder of split '" + split +
                       "', which holds only its scenes; choose a folder outside it");
    }
  }
}

// The dataset as `generate-dataset verify` checks it: a damaged split is refused.
long CheckScenes(const dataset::Manifest& manifest, const std::string& split, int threads) {
  long files = 0;
  std::vector<std::string> problems;
  {
    Progress progress("view: checking",
                      static_cast<std::int64_t>(manifest.Split(split).scenes.size()));
    problems = dataset::VerifySplit(manifest, split, threads, &progress, &files);
    progress.Finish();
  }
  if (!problems.empty()) {
    throw InputError("split '" + split + "' of '" + manifest.root().string() +
                     "' does not match its manifest: " + problems.front() +
                     (problems.size() > 1
                          ? " (and " + std::to_string(problems.size() - 1) + " more problem(s))"
                          : std::string()) +
                     "; `generate-dataset verify " + manifest.root().string() + "` lists them");
  }
  return files;
}

// index.js: the split and the pages of its scene list.
OrderedJson IndexJson(const dataset::Manifest& manifest, const dataset::SplitEntry& split,
                      int pages) {
  OrderedJson j;
  j["dataset"] = fs::absolute(manifest.root()).lexically_normal().string();
  j["split"] = split.name;
  j["preset"] = split.preset;
  j["engine"] = split.engine;
  j["engine_version"] = split.engine_version;
  j["frames_kept"] = dataset::FramesKeptName(split.frames_kept);
  j["outputs"] = split.outputs;
  j["futures"] = split.futures;
  j["frames"] = split.frames;
  j["grid"] = split.grid;
  j["width"] = split.width;
  j["height"] = split.height;
  j["fps"] = split.preset_config.at("timing").at("fps");
  j["track_step"] = 1.0 / (1 << TrackQuantumShift(split.width, split.height));
  j["scenes"] = split.scenes.size();
  j["page_size"] = kListPageSize;
  OrderedJson links = OrderedJson::array();
  for (int p = 0; p < pages; ++p) links.push_back(UrlOf(DataDir() / ListPageScript(p)));
  j["pages"] = links;
  j["generator"] = manifest.generator();
  j["viewer"] = dataset::ThisGenerator();
  return j;
}

// Removes the staging folder unless the run got as far as renaming it.
class StagingFolder {
 public:
  explicit StagingFolder(fs::path dir) : dir_(std::move(dir)) {
    std::error_code ec;
    fs::remove_all(dir_, ec);  // a killed run's
    fs::create_directories(dir_ / ListPageScript(0).parent_path(), ec);
    if (ec) throw IoError("cannot create '" + dir_.string() + "': " + ec.message());
  }
  ~StagingFolder() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;
  const fs::path& path() const { return dir_; }

 private:
  fs::path dir_;
};

}  // namespace

ViewerSummary WriteViewer(const ViewerConfig& config) {
  const auto start = std::chrono::steady_clock::now();
  if (config.dataset.empty()) throw InputError("view: a dataset root is required");
  const dataset::Manifest manifest = dataset::Manifest::Read(config.dataset);
  const dataset::SplitEntry& split = manifest.Split(config.split);
  const fs::path out =
      config.out.empty() ? dataset::DefaultViewerDir(config.dataset, config.split) : config.out;
  CheckOutsideTheData(manifest, out);
  const int threads = ResolveThreads(config.threads);
  ViewerSummary summary;
  summary.files_checked = CheckScenes(manifest, config.split, threads);

  const WriterLock lock(out, {}, "--out");
  const std::vector<dataset::SceneFiles> scenes = dataset::SplitScenes(manifest, config.split);
  const std::int64_t n = static_cast<std::int64_t>(scenes.size());
  SceneContext context;
  context.dataset_link = Resolved(manifest.root()).lexically_relative(Resolved(out));
  std::vector<OrderedJson> entries(static_cast<std::size_t>(n));
  {
    const StagingFolder staging(out / DataStagingDir());
    Progress progress("view: writing", n);
    ParallelFor(n, threads, [&](std::int64_t i) {
      SceneContext c = context;
      const auto k = static_cast<std::size_t>(i);
      c.position = static_cast<int>(i);
      c.previous = i > 0 ? scenes[k - 1].id() : "";
      c.next = i + 1 < n ? scenes[k + 1].id() : "";
      entries[k] = WriteSceneData(scenes[k], c, staging.path());
      progress.Advance();
    });
    progress.Finish();
    // the list's pages, the index, then the whole folder in one rename
    const int pages = static_cast<int>((n + kListPageSize - 1) / kListPageSize);
    for (int p = 0; p < pages; ++p) {
      OrderedJson page = OrderedJson::array();
      for (std::int64_t i = std::int64_t{p} * kListPageSize;
           i < std::min<std::int64_t>(n, std::int64_t{p + 1} * kListPageSize); ++i) {
        page.push_back(entries[static_cast<std::size_t>(i)]);
      }
      WriteFileAtomic(staging.path() / ListPageScript(p),
                      DataScript("ftViewer.page", {{"page", p}, {"scenes", page}}));
    }
    WriteFileAtomic(staging.path() / IndexScript(),
                    DataScript("ftViewer.index", IndexJson(manifest, split, pages)));
    CommitDirectory(staging.path(), out / DataDir());
  }
  summary.page = out / dataset::kViewerPage;
  WriteFileAtomic(summary.page, ViewerPageHtml());
  summary.scenes = static_cast<int>(n);
  summary.futures = static_cast<int>(n) * split.futures;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace ft::viewer
