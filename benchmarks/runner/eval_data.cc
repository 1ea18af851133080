#include "benchmarks/runner/eval_data.h"

#include "core/error.h"
#include "dataset/layout.h"
#include "dataset/scene_files.h"
#include "metrics/fvmd_features.h"
#include "scenes/scene_json.h"

namespace ft::benchmarks {
namespace fs = std::filesystem;

namespace {

std::string Quote(const fs::path& p) { return "'" + p.string() + "'"; }

// What the metrics need of every scene of a split: T and the grid large enough for FVMD.
void CheckSplitSizes(const dataset::Manifest& manifest, const dataset::SplitEntry& split) {
  const std::string where = Quote(manifest.path()) + ": split '" + split.name + "' has ";
  if (split.frames < metrics::kFvmdClipFrames || split.grid < metrics::kFvmdCellsPerAxis) {
    throw InputError(where + "T = " + std::to_string(split.frames) + " and a " +
                     std::to_string(split.grid) + " x " + std::to_string(split.grid) +
                     " grid, expected T >= 16 and Gy, Gx >= 4");
  }
  if (std::int64_t{split.futures} * metrics::FvmdClipsPerSample(split.frames) < 2) {
    throw InputError(where + std::to_string(split.futures) +
                     " future(s) of T = " + std::to_string(split.frames) +
                     ": one FVMD clip per scene, expected at least 2 futures or T >= 17");
  }
  if (split.scenes.empty()) throw InputError(where + "no scenes");
}

EvalScene LoadScene(const dataset::SceneFiles& files, int frames, bool with_frame1) {
  EvalScene s;
  s.id = files.id();
  s.index = files.index();
  files.CheckExists();
  const fs::path scene_json = files.Path(dataset::kSceneJson);
  s.spec = scenes::ReadSceneJson(scene_json);
  if (s.spec.timing.frames != frames) {
    throw InputError(Quote(files.Path(dataset::kTracksNpy)) + ": T = " + std::to_string(frames) +
                     " frames but scene.json's timing says " +
                     std::to_string(s.spec.timing.frames));
  }

  // frame 0 (and frame 1 of the first future when asked for and kept)
  s.image = files.ReadImage();
  if (s.image.width != s.spec.camera.width || s.image.height != s.spec.camera.height) {
    throw InputError(Quote(files.Path(dataset::kImagePng)) + ": expected an RGB image of " +
                     std::to_string(s.spec.camera.width) + " x " +
                     std::to_string(s.spec.camera.height) + " px (scene.json's camera)");
  }
  if (with_frame1) s.frame1 = files.ReadFrameRgb(0, 1);

  // the true futures, and the object ids under the query grid
  s.tracks = files.ReadTracks();
  const NpyArray obj = files.ReadQueryObjects();
  const std::uint8_t* ids = obj.Data<std::uint8_t>();
  s.objects.assign(ids, ids + obj.NumElements());

  const dataset::SceneEntry& entry = files.entry();
  s.fingerprint = entry.Sha256(dataset::kSceneJson) + entry.Sha256(dataset::kImagePng) +
                  entry.Sha256(dataset::kTracksNpy);
  return s;
}

}  // namespace

EvalSplit LoadEvalSplit(const dataset::Manifest& manifest, const std::string& split,
                        bool with_frame1) {
  const dataset::SplitEntry& entry = manifest.Split(split);
  CheckSplitSizes(manifest, entry);
  EvalSplit out;
  out.name = split;
  out.engine = entry.engine;
  out.engine_version = entry.engine_version;
  out.preset = entry.preset;
  out.frames_kept = dataset::FramesKeptName(entry.frames_kept);
  out.keeps_frame1 = entry.has_frames() && entry.has_output("rgb");
  for (const dataset::SceneFiles& files : dataset::SplitScenes(manifest, split)) {
    out.scenes.push_back(LoadScene(files, entry.frames, with_frame1 && out.keeps_frame1));
  }
  return out;
}

}  // namespace ft::benchmarks
