#pragma once
// The dataset's file layout (docs/format.md), stated once: every path into a dataset root is
// built here, by the generator that writes it and by every reader.
//
//   ROOT/dataset.json                        the manifest (dataset/manifest.h)
//   ROOT/dataset.shard-I-of-N.json           a shard's manifest, until `merge`
//   ROOT/.lock, ROOT/.lock.shard-I-of-N      the writers' locks, while a run writes: named by
//                                            core/writer_lock.h, the same in every folder a
//                                            tool writes (datasets, --out of the other tools)
//   ROOT/<split>/<scene>/                    one scene, <scene> = SceneId(index) ("00042")
//   ROOT/<split>/.<scene>.staging/           a scene being written (renamed into place)
//   ROOT/<split>/.<scene>.record.json        a written scene's manifest entry, kept until the
//                                            run's manifest is written (resuming a killed run)
//   .../<scene>/scene.json, image.png, mask.png, poses.npy, tracks.npy, visible.npy,
//               query_objects.npy
//   .../<scene>/frames/fFFF/rgb_TTTTT.png, mask_TTTTT.png   (frames kept "all")
//   .../<scene>/frames/fFFF/depth.npy, forward_flow.npy, backward_flow.npy, events.json
//                                                           (outputs depth, flow, events)
//   ROOT/<split>.view/index.html             the split's browser viewer, by default
//                                            (`generate-dataset view`; not part of the data:
//                                            no manifest entry, never read by a reader)
#include <filesystem>
#include <string>

namespace ft::dataset {

// File names inside a scene directory.
inline constexpr char kSceneJson[] = "scene.json";
inline constexpr char kImagePng[] = "image.png";
inline constexpr char kMaskPng[] = "mask.png";
inline constexpr char kPosesNpy[] = "poses.npy";
inline constexpr char kTracksNpy[] = "tracks.npy";
inline constexpr char kVisibleNpy[] = "visible.npy";
inline constexpr char kQueryObjectsNpy[] = "query_objects.npy";
inline constexpr char kManifestJson[] = "dataset.json";
// The page of a viewer folder (`generate-dataset view`).
inline constexpr char kViewerPage[] = "index.html";

// "%05d" of a scene index.
std::string SceneId(int index);
// "f%03d" of a future index: its folder in frames/, and the stem of its files elsewhere.
std::string FutureName(int future);

// ROOT/dataset.json.
std::filesystem::path ManifestPath(const std::filesystem::path& root);
// ROOT/dataset.shard-I-of-N.json.
std::filesystem::path ShardManifestPath(const std::filesystem::path& root, int shard_index,
                                        int shard_count);
// Whether `name` is a shard manifest's file name.
bool IsShardManifestName(const std::string& name);
// ROOT/<split>.
std::filesystem::path SplitDir(const std::filesystem::path& root, const std::string& split);
// ROOT/<split>/<scene id>.
std::filesystem::path SceneDir(const std::filesystem::path& root, const std::string& split,
                               const std::string& scene_id);
// ROOT/<split>/.<scene id>.staging: where a scene is written before it is renamed into place.
std::filesystem::path SceneStagingDir(const std::filesystem::path& root, const std::string& split,
                                      const std::string& scene_id);

// ROOT/<split>/.<scene id>.record.json: the manifest entry of a scene written by a run that has
// not yet written its manifest, so that a rerun after a kill keeps the scene.
std::filesystem::path SceneRecordPath(const std::filesystem::path& root, const std::string& split,
                                      const std::string& scene_id);

// ROOT/<split>.view: where `generate-dataset view` writes the split's viewer unless told
// otherwise (a split name holds no '.', so no split is called so), and where the leaderboard
// looks for it.
std::filesystem::path DefaultViewerDir(const std::filesystem::path& root, const std::string& split);

// Paths of a kept frame relative to a scene directory: frames/fFFF/rgb_TTTTT.png and
// frames/fFFF/mask_TTTTT.png (future F, frame T; frame 0 is the initial state).
std::filesystem::path FutureFramesDir(int future);
std::filesystem::path FrameRgbPath(int future, int frame);
std::filesystem::path FrameMaskPath(int future, int frame);
// Per-future files of the optional outputs, relative to a scene directory:
// frames/fFFF/depth.npy, forward_flow.npy, backward_flow.npy and events.json.
std::filesystem::path FutureDepthPath(int future);
std::filesystem::path FutureForwardFlowPath(int future);
std::filesystem::path FutureBackwardFlowPath(int future);
std::filesystem::path FutureEventsPath(int future);

}  // namespace ft::dataset
