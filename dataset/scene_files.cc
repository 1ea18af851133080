#include "dataset/scene_files.h"

#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "dataset/layout.h"

namespace ft::dataset {
namespace fs = std::filesystem;

namespace {

std::string Quote(const fs::path& p) { return "'" + p.string() + "'"; }

}  // namespace

SceneFiles::SceneFiles(const fs::path& root, const SplitEntry& split, const SceneEntry& scene)
    : scene_(scene), dir_(SceneDir(root, split.name, scene.id)) {
  split_.name = split.name;
  split_.preset = split.preset;
  split_.engine = split.engine;
  split_.engine_version = split.engine_version;
  split_.frames_kept = split.frames_kept;
  split_.outputs = split.outputs;
  split_.futures = split.futures;
  split_.frames = split.frames;
  split_.grid = split.grid;
  split_.width = split.width;
  split_.height = split.height;
}

void SceneFiles::CheckExists() const {
  if (!fs::is_directory(dir_)) {
    throw InputError("scene directory " + Quote(dir_) + " is listed in " + kManifestJson +
                     " but missing");
  }
}

OrderedJson SceneFiles::ReadSceneJson() const { return ReadJsonObject(kSceneJson); }

OrderedJson SceneFiles::ReadEvents(int future) const {
  OrderedJson j = ReadJsonObject(FutureEventsPath(future));
  if (!j.contains("collisions") || !j["collisions"].is_array()) {
    throw InputError(Quote(Path(FutureEventsPath(future))) + ": expected a \"collisions\" array");
  }
  return j;
}

OrderedJson SceneFiles::ReadJsonObject(const fs::path& relative) const {
  const fs::path path = Path(relative);
  const OrderedJson j = ParseOrderedJson(ReadFile(path), path.string());
  if (!j.is_object()) throw InputError(Quote(path) + ": expected a JSON object");
  return j;
}

Image8 SceneFiles::ReadImageFile(const fs::path& relative, int channels) const {
  const fs::path path = Path(relative);
  Image8 im = ReadPng(path);
  if (im.channels != channels || im.width != split_.width || im.height != split_.height) {
    throw InputError(Quote(path) + ": expected " + (channels == 3 ? "an RGB" : "a one-channel") +
                     " image of " + std::to_string(split_.width) + " x " +
                     std::to_string(split_.height) + " px (the split's camera), got " +
                     std::to_string(im.width) + " x " + std::to_string(im.height) + " x " +
                     std::to_string(im.channels));
  }
  return im;
}

Image8 SceneFiles::ReadImage() const { return ReadImageFile(kImagePng, 3); }
Image8 SceneFiles::ReadMask() const { return ReadImageFile(kMaskPng, 1); }

bool SceneFiles::HasFrame(int future, int frame) const {
  return fs::is_regular_file(Path(FrameRgbPath(future, frame)));
}
Image8 SceneFiles::ReadFrameRgb(int future, int frame) const {
  return ReadImageFile(FrameRgbPath(future, frame), 3);
}
Image8 SceneFiles::ReadFrameMask(int future, int frame) const {
  return ReadImageFile(FrameMaskPath(future, frame), 1);
}

std::vector<Image8> SceneFiles::ReadConditioningFrames(int count) const {
  std::vector<Image8> frames{ReadImage()};
  if (count >= 2) {
    if (!HasFrame(0, 1)) {
      throw InputError(Quote(Path(FrameRgbPath(0, 1))) +
                       ": conditioning on frames 0 and 1 needs frame 1 of future 0, which the "
                       "split did not keep (generate it with --frames all)");
    }
    frames.push_back(ReadFrameRgb(0, 1));
  }
  return frames;
}

void SceneFiles::CheckArray(const std::string& name, const std::string& dtype,
                            const std::vector<std::int64_t>& shape) const {
  const std::int64_t f = split_.futures, t = split_.frames, g = split_.grid, n = scene_.objects;
  struct Want {
    DType dtype;
    std::vector<std::int64_t> shape;
    const char* axes;
  };
  const Want want = name == kTracksNpy ? Want{DType::kFloat32, {f, t, g, g, 2}, "[F, T, Gy, Gx, 2]"}
                    : name == kVisibleNpy      ? Want{DType::kUInt8, {f, t, g, g}, "[F, T, Gy, Gx]"}
                    : name == kPosesNpy        ? Want{DType::kFloat32, {f, t, n, 7}, "[F, T, N, 7]"}
                    : name == kQueryObjectsNpy ? Want{DType::kUInt8, {g, g}, "[Gy, Gx]"}
                                               : Want{DType::kUInt8, {}, nullptr};
  FT_CHECK_MSG(want.axes != nullptr, "not an array file of a scene: " << name);
  if (dtype != DTypeName(want.dtype) || shape != want.shape) {
    throw InputError(Quote(Path(name)) + ": expected " + DTypeName(want.dtype) + " " +
                     ShapeToString(want.shape) + " = " + want.axes + " (from " + kManifestJson +
                     "), got " + dtype + " " + ShapeToString(shape));
  }
}

void SceneFiles::CheckTracksFinite(const float* x, std::int64_t count) const {
  for (std::int64_t i = 0; i < count; ++i) {
    if (!std::isfinite(x[i])) {
      throw InputError(Quote(Path(kTracksNpy)) + ": non-finite value at flat index " +
                       std::to_string(i));
    }
  }
}

NpyArray SceneFiles::ReadArray(const char* name) const {
  NpyArray a = ReadNpy(Path(name));
  CheckArray(name, DTypeName(a.dtype), a.shape);
  return a;
}

NpyArray SceneFiles::ReadTracks() const {
  NpyArray a = ReadArray(kTracksNpy);
  CheckTracksFinite(a.Data<float>(), a.NumElements());
  return a;
}

NpyArray SceneFiles::ReadVisible() const { return ReadArray(kVisibleNpy); }
NpyArray SceneFiles::ReadQueryObjects() const { return ReadArray(kQueryObjectsNpy); }
NpyArray SceneFiles::ReadPoses() const { return ReadArray(kPosesNpy); }

NpyArray SceneFiles::ReadShapedArray(const fs::path& name, DType dtype,
                                     const std::vector<std::int64_t>& shape,
                                     const char* axes) const {
  const fs::path path = Path(name);
  NpyArray a = ReadNpy(path);
  if (a.dtype != dtype || a.shape != shape) {
    throw InputError(Quote(path) + ": expected " + DTypeName(dtype) + " " + ShapeToString(shape) +
                     " = " + axes + " (from " + kManifestJson + "), got " + DTypeName(a.dtype) +
                     " " + ShapeToString(a.shape));
  }
  return a;
}

NpyArray SceneFiles::ReadDepth(int future) const {
  const std::int64_t t = split_.frames, h = split_.height, w = split_.width;
  return ReadShapedArray(FutureDepthPath(future), DType::kFloat32, {t, h, w}, "[T, H, W]");
}

NpyArray SceneFiles::ReadForwardFlow(int future) const {
  const std::int64_t t = split_.frames, h = split_.height, w = split_.width;
  return ReadShapedArray(FutureForwardFlowPath(future), DType::kFloat32, {t, h, w, 2},
                         "[T, H, W, 2]");
}

NpyArray SceneFiles::ReadBackwardFlow(int future) const {
  const std::int64_t t = split_.frames, h = split_.height, w = split_.width;
  return ReadShapedArray(FutureBackwardFlowPath(future), DType::kFloat32, {t, h, w, 2},
                         "[T, H, W, 2]");
}

std::vector<SceneFiles> SplitScenes(const Manifest& manifest, const std::string& name) {
  const SplitEntry& split = manifest.Split(name);
  std::vector<SceneFiles> scenes;
  scenes.reserve(split.scenes.size());
  for (const SceneEntry& s : split.scenes) scenes.emplace_back(manifest.root(), split, s);
  return scenes;
}

}  // namespace ft::dataset
