#pragma once
// `generate-dataset view DATASET [--split S] [--out DIR]`: a static page for looking at a split
// in a browser, opened from file:// without a network (docs/generator.md, "The viewer"): the
// scene list with frame-0 thumbnails, and per scene its futures one at a time or side by side,
// a frame slider and a play button, tracks over the frame (all, moving only, one object),
// masks, depth and flow where the split has them, scene.json's parameters and the collisions
// on the timeline. The page loads only what it shows: one list page, one scene, the futures on
// screen (viewer_layout.h names the files).
#include <filesystem>
#include <string>

namespace ft::viewer {

struct ViewerConfig {
  std::filesystem::path dataset;  // the dataset root
  std::string split = "eval-id";
  std::filesystem::path out;  // the viewer folder; empty: dataset::DefaultViewerDir
  int threads = 0;            // 0: all cores
};

struct ViewerSummary {
  int scenes = 0;
  int futures = 0;             // summed over the scenes
  long files_checked = 0;      // dataset files checked against the manifest
  std::filesystem::path page;  // <out>/index.html
  double seconds = 0;
};

// Checks the split's scenes as `generate-dataset verify` does (dataset::VerifySplit) and
// refuses a damaged one with an ft::InputError naming its first problem's file, before it
// writes; then, holding the lock of the viewer folder (core/writer_lock.h), writes the data
// into a staging folder, renames it into place whole and writes the page, so the folder never
// holds a mix of two runs and a failed run leaves the previous viewer as it was. The manifest is
// read once (a dataset extended meanwhile is viewed as it was then). ft::InputError also for a
// split the dataset lacks and for an --out that is the dataset root or lies in its split
// folders; ft::IoError for a failed write or a folder another process writes.
ViewerSummary WriteViewer(const ViewerConfig& config);

}  // namespace ft::viewer
