#include "reports/pictures.h"

#include <algorithm>

#include "benchmarks/runner/prediction_cache.h"
#include "core/atomic_file.h"
#include "dataset/layout.h"
#include "dataset/scene_files.h"

namespace ft::reports {

namespace {

// tracks drawn per side of the grid in the HTML pictures (at most)
constexpr int kPictureTracksPerSide = 11;

// Sample 0 of every stride-th track in both directions, [T, points, 2].
TrackPicture PictureTracks(const float* sample0, int frames, int gy, int gx, int stride) {
  TrackPicture p;
  for (int t = 0; t < frames; ++t) {
    for (int y = stride / 2; y < gy; y += stride) {
      for (int x = stride / 2; x < gx; x += stride) {
        const float* v = sample0 + ((static_cast<std::size_t>(t) * gy + y) * gx + x) * 2;
        p.xy.push_back(v[0]);
        p.xy.push_back(v[1]);
      }
    }
  }
  return p;
}

}  // namespace

std::vector<ScenePicture> SplitPictures(const dataset::Manifest& data,
                                        const benchmarks::SplitScore& split, int samples,
                                        int count) {
  const int stride =
      std::max(1, (std::max(split.grid_y, split.grid_x) + kPictureTracksPerSide - 1) /
                      kPictureTracksPerSide);
  const std::vector<std::int64_t> shape = {samples, split.frames, split.grid_y, split.grid_x, 2};
  const std::vector<dataset::SceneFiles> scenes = dataset::SplitScenes(data, split.name);
  const int shown = std::min<int>(count, static_cast<int>(scenes.size()));
  std::vector<ScenePicture> pictures;
  for (int i = 0; i < shown; ++i) {
    const dataset::SceneFiles& scene = scenes[static_cast<std::size_t>(i)];
    ScenePicture p;
    p.id = scene.id();
    const Image8 image = scene.ReadImage();
    p.image_png = ReadFile(scene.Path(dataset::kImagePng));
    p.width = image.width;
    p.height = image.height;
    p.frames = split.frames;
    const NpyArray truth = scene.ReadTracks();
    p.truth = PictureTracks(truth.Data<float>(), p.frames, split.grid_y, split.grid_x, stride);
    p.points = static_cast<int>(p.truth.xy.size() / 2 / p.frames);
    // sample 0 of every method that scored this scene
    for (const benchmarks::MethodScore& m : split.methods) {
      for (const benchmarks::SceneScore& sc : m.scenes) {
        if (sc.id != p.id) continue;
        const NpyArray pred = benchmarks::ReadCachedSamples(sc.samples, shape);
        p.methods.push_back(
            PictureTracks(pred.Data<float>(), p.frames, split.grid_y, split.grid_x, stride));
      }
    }
    pictures.push_back(std::move(p));
  }
  return pictures;
}

}  // namespace ft::reports
