#include "model/sample_split.h"

#include <chrono>
#include <cstdio>
#include <vector>

#include "core/error.h"
#include "core/npy.h"
#include "core/rng.h"
#include "dataset/manifest.h"
#include "dataset/scene_files.h"
#include "model/track_model.h"

namespace ft::model {

void SampleSplit(const SampleSplitConfig& c, const std::function<void(const std::string&)>& log) {
  SetNumThreads(c.threads);
  const TrackModel model = TrackModel::Load(c.checkpoint);
  const dataset::Manifest manifest = dataset::Manifest::Read(c.data);
  const dataset::SplitEntry& split = manifest.Split(c.split);
  std::vector<dataset::SceneFiles> scenes = dataset::SplitScenes(manifest, c.split);
  if (c.max_scenes > 0 && static_cast<int>(scenes.size()) > c.max_scenes)
    scenes.erase(scenes.begin() + c.max_scenes, scenes.end());
  if (scenes.empty()) throw InputError("split '" + c.split + "' is empty");
  model.CheckCompatible(split.frames, split.grid, split.grid, split.width);
  if (c.reconstruct && split.futures < c.k)
    throw InputError("--reconstruct: split '" + c.split + "' has " + std::to_string(split.futures) +
                     " futures per scene, fewer than --k " + std::to_string(c.k));
  const int t = model.frames(), g = model.grid();
  const std::int64_t per = static_cast<std::int64_t>(t) * g * g * 2;
  std::vector<float> pred, gt;
  std::vector<std::uint8_t> objects;
  for (const dataset::SceneFiles& scene : scenes) {
    const std::vector<Image8> frames = scene.ReadConditioningFrames(model.cond_frames());
    const auto t0 = std::chrono::steady_clock::now();
    NpyArray a;
    if (!c.gt.empty() || c.reconstruct) a = scene.ReadTracks();
    std::vector<float> s;
    if (c.reconstruct) {
      const std::vector<float> truth(a.Data<float>(), a.Data<float>() + c.k * per);
      s = model.Reconstruct({frames[0]}, truth, c.k);
    } else {
      s = model.Sample(frames, c.k,
                       SceneSeed(c.seed, c.split, static_cast<std::uint64_t>(scene.index())));
    }
    char line[160];
    std::snprintf(line, sizeof line, "scene %s: %d %s in %.1f s", scene.id().c_str(), c.k,
                  c.reconstruct ? "reconstructions" : "samples",
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    log(line);
    pred.insert(pred.end(), s.begin(), s.end());
    if (!c.gt.empty()) gt.insert(gt.end(), a.Data<float>(), a.Data<float>() + a.NumElements());
    if (!c.objects.empty()) {
      const NpyArray o = scene.ReadQueryObjects();
      objects.insert(objects.end(), o.Data<std::uint8_t>(), o.Data<std::uint8_t>() + g * g);
    }
  }
  const std::int64_t n = static_cast<std::int64_t>(scenes.size());
  WriteNpy(c.pred, {n, c.k, t, g, g, 2}, pred);
  if (!c.gt.empty()) WriteNpy(c.gt, {n, split.futures, t, g, g, 2}, gt);
  if (!c.objects.empty()) WriteNpy(c.objects, {n, g, g}, objects);
  char line[400];
  std::snprintf(line, sizeof line, "wrote %s [%lld, %d, %d, %d, %d, 2]", c.pred.string().c_str(),
                static_cast<long long>(n), c.k, t, g, g);
  log(line);
}

}  // namespace ft::model
