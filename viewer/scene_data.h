#pragma once
// What the viewer holds of one scene: its data script (scene.json, the query objects, its
// futures' scripts, links to frame 0) and per future a data script (the tracks, visibility,
// moving points, links to its kept frames, its collisions) and the pictures of its depth and
// flow (viewer_layout.h names the files, track_codec.h and field_images.h say how they hold the
// arrays). Everything is read through dataset::SceneFiles, so every array is checked against the
// manifest.
#include <filesystem>
#include <string>

#include "core/json_io.h"
#include "dataset/scene_files.h"

namespace ft::viewer {

// Where the scene sits among the split's scenes, and how the viewer folder reaches its files.
struct SceneContext {
  std::filesystem::path dataset_link;  // the dataset root relative to the viewer folder
  int position = 0;                    // its place in the split's scene list (0-based)
  std::string previous;                // the previous scene's id in the list, "" for none
  std::string next;                    // the next one's, "" for none
};

// Writes the scene's files into `data_dir` (the viewer's data folder or its staging; each file
// atomically) and returns its entry of the scene list: id, index, objects, thumb (frame 0's
// link), script. Throws what the dataset's readers throw for a file that does not match the
// manifest, and ft::IoError for a failed write.
OrderedJson WriteSceneData(const dataset::SceneFiles& scene, const SceneContext& context,
                           const std::filesystem::path& data_dir);

// `value` with every integer beyond 2^53 in magnitude (seeds) written as a decimal string, which
// a page's JavaScript numbers would otherwise round.
OrderedJson WithExactIntegers(const OrderedJson& value);

}  // namespace ft::viewer
