#include "benchmarks/eval_data.h"

#include <cmath>

#include "core/error.h"
#include "dataset/manifest.h"
#include "metrics/fvmd_features.h"
#include "scenes/scene_json.h"

namespace ft::benchmarks {
namespace fs = std::filesystem;

namespace {

std::string Quote(const fs::path& p) { return "'" + p.string() + "'"; }

// The sha256 of `file` in a manifest scene entry ("" if not listed).
std::string ListedSha(const OrderedJson& scene, const std::string& file) {
  if (!scene.contains("files") || !scene["files"].contains(file)) return "";
  const OrderedJson& f = scene["files"][file];
  return f.is_object()   ? f.value("sha256", std::string())
         : f.is_string() ? f.get<std::string>()
                         : "";
}

EvalScene LoadScene(const fs::path& dir, const std::string& id, int index) {
  EvalScene s;
  s.id = id;
  s.index = index;
  s.dir = dir;
  if (!fs::is_directory(dir)) {
    throw InputError("benchmarks::LoadEvalSplit(): scene directory " + Quote(dir) +
                     " is listed in dataset.json but missing");
  }
  s.spec = scenes::ReadSceneJson(dir / "scene.json");

  // frame 0 (and frame 1 of the first future when kept)
  s.image = ReadPng(dir / "image.png");
  if (s.image.channels != 3 || s.image.width != s.spec.camera.width ||
      s.image.height != s.spec.camera.height) {
    throw InputError(Quote(dir / "image.png") + ": expected an RGB image of " +
                     std::to_string(s.spec.camera.width) + " x " +
                     std::to_string(s.spec.camera.height) + " px (scene.json's camera)");
  }
  const fs::path f1 = dir / "frames" / "f000" / "rgb_00001.png";
  if (fs::is_regular_file(f1)) s.frame1 = ReadPng(f1);

  // the true futures
  const fs::path tracks_path = dir / "tracks.npy";
  s.tracks = ReadNpy(tracks_path);
  const auto& sh = s.tracks.shape;
  if (s.tracks.dtype != DType::kFloat32 || sh.size() != 5 || sh[4] != 2 || sh[0] < 1 ||
      sh[1] < metrics::kFvmdClipFrames || sh[2] < metrics::kFvmdCellsPerAxis ||
      sh[3] < metrics::kFvmdCellsPerAxis) {
    throw InputError(Quote(tracks_path) + ": expected float32 [F, T, Gy, Gx, 2] with F >= 1, " +
                     "T >= 16, Gy, Gx >= 4, got " + DTypeName(s.tracks.dtype) + " " +
                     ShapeToString(sh));
  }
  if (sh[1] != s.spec.timing.frames) {
    throw InputError(Quote(tracks_path) + ": T = " + std::to_string(sh[1]) +
                     " frames but scene.json's timing says " +
                     std::to_string(s.spec.timing.frames));
  }
  if (sh[0] * (sh[1] - metrics::kFvmdClipFrames + 1) < 2) {
    throw InputError(Quote(tracks_path) + ": " + ShapeToString(sh) +
                     " gives one FVMD clip, expected at least 2 futures or T >= 17");
  }
  const float* x = s.tracks.Data<float>();
  for (std::int64_t i = 0; i < s.tracks.NumElements(); ++i) {
    if (!std::isfinite(x[i])) {
      throw InputError(Quote(tracks_path) + ": non-finite value at flat index " +
                       std::to_string(i));
    }
  }

  // object ids under the query grid
  const fs::path obj_path = dir / "query_objects.npy";
  const NpyArray obj = ReadNpy(obj_path);
  if (obj.dtype != DType::kUInt8 || obj.shape != std::vector<std::int64_t>{sh[2], sh[3]}) {
    throw InputError(Quote(obj_path) + ": expected uint8 " + ShapeToString({sh[2], sh[3]}) +
                     " = [Gy, Gx], got " + DTypeName(obj.dtype) + " " + ShapeToString(obj.shape));
  }
  const std::uint8_t* ids = obj.Data<std::uint8_t>();
  s.objects.assign(ids, ids + obj.NumElements());
  return s;
}

}  // namespace

std::vector<std::string> ManifestSplits(const fs::path& root) {
  const OrderedJson m = dataset::ReadManifest(root / "dataset.json");
  std::vector<std::string> names;
  for (const auto& [name, entry] : m.at("splits").items()) names.push_back(name);
  return names;
}

EvalSplit LoadEvalSplit(const fs::path& root, const std::string& split) {
  const fs::path manifest_path = root / "dataset.json";
  const OrderedJson m = dataset::ReadManifest(manifest_path);
  const OrderedJson& splits = m.at("splits");
  if (!splits.contains(split)) {
    std::string names;
    for (const auto& [name, entry] : splits.items()) names += (names.empty() ? "" : ", ") + name;
    throw InputError(Quote(manifest_path) + ": no split '" + split +
                     "' (the dataset has: " + (names.empty() ? "none" : names) + ")");
  }
  const OrderedJson& entry = splits[split];
  EvalSplit out;
  out.name = split;
  const OrderedJson engine = entry.value("engine", OrderedJson::object());
  out.engine = engine.value("name", std::string());
  out.engine_version = engine.value("version", std::string());
  out.preset = entry.value("config", OrderedJson::object()).value("preset", std::string());

  // every listed scene, then one T and grid for all of them
  for (const auto& scene : entry.at("scenes")) {
    const std::string id = scene.at("id").get<std::string>();
    EvalScene s = LoadScene(root / split / id, id, scene.at("index").get<int>());
    s.fingerprint = ListedSha(scene, "scene.json") + ListedSha(scene, "image.png") +
                    ListedSha(scene, "tracks.npy");
    out.scenes.push_back(std::move(s));
  }
  if (out.scenes.empty()) {
    throw InputError(Quote(manifest_path) + ": split '" + split + "' has no scenes");
  }
  const EvalScene& first = out.scenes.front();
  for (const EvalScene& s : out.scenes) {
    if (s.frames() != first.frames() || s.grid_y() != first.grid_y() ||
        s.grid_x() != first.grid_x()) {
      throw InputError(Quote(s.dir / "tracks.npy") + ": shape " + ShapeToString(s.tracks.shape) +
                       " differs in T or grid from " + Quote(first.dir / "tracks.npy") + " " +
                       ShapeToString(first.tracks.shape) + ", expected one T and grid per split");
    }
  }
  return out;
}

}  // namespace ft::benchmarks
