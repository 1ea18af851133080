#pragma once
// One scene of a split on disk: its folder and typed loads of its files, each checked against
// the sizes the manifest gives (dtype, shape; docs/format.md). Errors are ft::InputError
// naming the file and what was expected; a file that cannot be read is ft::IoError.
#include <filesystem>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "core/npy.h"
#include "core/png.h"
#include "dataset/manifest.h"

namespace ft::dataset {

class SceneFiles {
 public:
  // `split` and `scene` are copied; `root` is the dataset root.
  SceneFiles(const std::filesystem::path& root, const SplitEntry& split, const SceneEntry& scene);

  const std::string& id() const { return scene_.id; }
  int index() const { return scene_.index; }
  const SceneEntry& entry() const { return scene_; }
  const std::filesystem::path& dir() const { return dir_; }
  // dir() / relative (a file name of layout.h, or FrameRgbPath(...)).
  std::filesystem::path Path(const std::filesystem::path& relative) const {
    return dir_ / relative;
  }

  // ft::InputError when the scene's folder is missing (listed in the manifest, not on disk).
  void CheckExists() const;

  // scene.json as written (scenes::ReadSceneJson parses it into a SceneSpec).
  OrderedJson ReadSceneJson() const;
  // image.png: RGB, width x height of the split.
  Image8 ReadImage() const;
  // mask.png: one channel of instance ids, width x height.
  Image8 ReadMask() const;
  // tracks.npy: float32 [F, T, Gy, Gx, 2], finite.
  NpyArray ReadTracks() const;
  // visible.npy: uint8 [F, T, Gy, Gx].
  NpyArray ReadVisible() const;
  // query_objects.npy: uint8 [Gy, Gx].
  NpyArray ReadQueryObjects() const;
  // poses.npy: float32 [F, T, N, 7].
  NpyArray ReadPoses() const;

  // The checks the Read*() of an array file apply, for readers that map the file themselves:
  // CheckArray() throws the ft::InputError ReadTracks() etc. throw unless `dtype` and `shape`
  // (of the file `name`: kTracksNpy, kVisibleNpy, kQueryObjectsNpy or kPosesNpy) are the
  // manifest's; CheckTracksFinite() that of ReadTracks() for a non-finite value.
  // `dtype` is DTypeName()'s name ("float32"), or any other name, which never matches.
  void CheckArray(const std::string& name, const std::string& dtype,
                  const std::vector<std::int64_t>& shape) const;
  void CheckTracksFinite(const float* data, std::int64_t count) const;

  // Whether frame `frame` of future `future` was kept (frames/fFFF/rgb_TTTTT.png exists).
  bool HasFrame(int future, int frame) const;
  // frames/fFFF/rgb_TTTTT.png (RGB) and mask_TTTTT.png (ids), width x height.
  Image8 ReadFrameRgb(int future, int frame) const;
  Image8 ReadFrameMask(int future, int frame) const;
  // The frames a forecaster conditions on: frame 0 (image.png), and with `count` 2 also frame 1
  // of future 0; ft::InputError naming frames/f000/rgb_00001.png when the split did not keep it.
  std::vector<Image8> ReadConditioningFrames(int count) const;

  // The optional outputs of future `future` (split().has_output("depth"), ...):
  // frames/fFFF/depth.npy, float32 [T, H, W] (m, +inf where nothing is hit);
  NpyArray ReadDepth(int future) const;
  // frames/fFFF/forward_flow.npy and backward_flow.npy, float32 [T, H, W, 2] ((x, y) px);
  NpyArray ReadForwardFlow(int future) const;
  NpyArray ReadBackwardFlow(int future) const;
  // frames/fFFF/events.json as written (an object with a "collisions" array).
  OrderedJson ReadEvents(int future) const;
  const SplitEntry& split() const { return split_; }

 private:
  Image8 ReadImageFile(const std::filesystem::path& relative, int channels) const;
  NpyArray ReadArray(const char* name) const;
  OrderedJson ReadJsonObject(const std::filesystem::path& relative) const;
  NpyArray ReadShapedArray(const std::filesystem::path& name, DType dtype,
                           const std::vector<std::int64_t>& shape, const char* axes) const;

  SplitEntry split_;  // scenes left empty
  SceneEntry scene_;
  std::filesystem::path dir_;
};

// The scenes of split `name` of the dataset at `manifest.root()`, in index order.
std::vector<SceneFiles> SplitScenes(const Manifest& manifest, const std::string& name);

}  // namespace ft::dataset
