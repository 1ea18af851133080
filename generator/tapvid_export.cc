#include "generator/tapvid_export.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <vector>

#include "core/error.h"
#include "core/parallel_for.h"
#include "core/rng.h"
#include "dataset/manifest.h"
#include "dataset/scene_files.h"
#include "generator/npz_writer.h"
#include "metrics/point_tracks.h"

namespace ft::generator {
namespace fs = std::filesystem;

namespace {

// --points: 0 = all, -1 = moving, else N.
long long ParsePoints(const std::string& text, int grid_points) {
  if (text == "all") return 0;
  if (text == "moving") return -1;
  long long n = 0;
  std::size_t used = 0;
  try {
    n = std::stoll(text, &used);
  } catch (const std::logic_error&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || n < 1 || n > grid_points) {
    throw InputError("--points: expected all, moving or a count 1.." + std::to_string(grid_points) +
                     " (the grid's points), got '" + text + "'");
  }
  return n;
}

// The exported points of one video, in grid order.
std::vector<int> SelectPoints(long long mode, const metrics::PointTrackView& gt, double sx,
                              double sy, std::uint64_t seed) {
  std::vector<int> all(static_cast<std::size_t>(gt.points));
  std::iota(all.begin(), all.end(), 0);
  if (mode == 0) return all;
  if (mode < 0) {
    const std::vector<std::uint8_t> moving = metrics::MovingPoints(gt, sx, sy);
    std::vector<int> out;
    for (int p = 0; p < gt.points; ++p) {
      if (moving[static_cast<std::size_t>(p)] != 0) out.push_back(p);
    }
    return out;
  }
  // N without replacement: a partial Fisher-Yates shuffle, then grid order
  Rng rng(seed);
  for (long long i = 0; i < mode; ++i) {
    const std::int64_t j = rng.UniformInt(i, gt.points - 1);
    std::swap(all[static_cast<std::size_t>(i)], all[static_cast<std::size_t>(j)]);
  }
  all.resize(static_cast<std::size_t>(mode));
  std::sort(all.begin(), all.end());
  return all;
}

}  // namespace

TapVidExportSummary ExportTapVid(const TapVidExportConfig& config) {
  const dataset::Manifest manifest = dataset::Manifest::Read(config.dataset);
  const dataset::SplitEntry& split = manifest.Split(config.split);
  if (!split.has_frames()) {
    throw InputError("export-tapvid: split '" + config.split + "' of '" + config.dataset.string() +
                     "' kept frames '" + dataset::FramesKeptName(split.frames_kept) +
                     "'; the videos need every frame (generate it with --frames all)");
  }
  const int T = split.frames, G = split.grid, W = split.width, H = split.height;
  const long long mode = ParsePoints(config.points, G * G);
  if (config.out.empty()) throw InputError("--out: an output folder is required");

  // one job per scene, each writing its futures
  const std::vector<dataset::SceneFiles> scenes = dataset::SplitScenes(manifest, config.split);
  TapVidExportSummary summary;
  summary.dir = config.out / config.split;
  const std::int64_t jobs = static_cast<std::int64_t>(scenes.size());
  std::vector<long long> points(static_cast<std::size_t>(jobs) * split.futures, 0);
  ParallelFor(jobs, ResolveThreads(config.threads), [&](std::int64_t job) {
    const dataset::SceneFiles& scene = scenes[static_cast<std::size_t>(job)];
    const NpyArray tracks = scene.ReadTracks();
    const NpyArray visible = scene.ReadVisible();
    for (int f = 0; f < split.futures; ++f) {
      const std::int64_t entries = std::int64_t{T} * G * G;
      const metrics::PointTrackView gt{tracks.Data<float>() + f * entries * 2,
                                       visible.Data<std::uint8_t>() + f * entries, T, G * G};
      const std::uint64_t seed =
          DeriveSeed(DeriveSeed(scene.entry().seed, HashString("export-tapvid")), f);
      const std::vector<int> chosen = SelectPoints(mode, gt, double{metrics::kTapVidFrameSize} / W,
                                                   double{metrics::kTapVidFrameSize} / H, seed);
      const std::int64_t n = static_cast<std::int64_t>(chosen.size());

      // the arrays, TAP-Vid's axis order: points first
      std::vector<std::uint8_t> video;
      video.reserve(static_cast<std::size_t>(T) * W * H * 3);
      for (int t = 0; t < T; ++t) {
        const Image8 frame = scene.ReadFrameRgb(f, t);
        video.insert(video.end(), frame.pixels.begin(), frame.pixels.end());
      }
      std::vector<float> query, target;
      std::vector<std::uint8_t> occluded;
      for (int p : chosen) {
        query.insert(query.end(), {0.0f, gt.Y(0, p), gt.X(0, p)});
        for (int t = 0; t < T; ++t) {
          target.insert(target.end(), {gt.X(t, p), gt.Y(t, p)});
          occluded.push_back(gt.Visible(t, p) ? 0 : 1);
        }
      }
      const fs::path dir = summary.dir / scene.id();
      std::error_code ec;
      fs::create_directories(dir, ec);
      if (ec) throw IoError("export-tapvid: cannot create '" + dir.string() + "': " + ec.message());
      char name[16];
      std::snprintf(name, sizeof name, "f%03d.npz", f);
      NpzWriter npz(dir / name);
      npz.Add("video", DType::kUInt8, {T, H, W, 3}, video.data());
      npz.Add("query_points", DType::kFloat32, {n, 3}, query.data());
      npz.Add("target_points", DType::kFloat32, {n, T, 2}, target.data());
      npz.AddBool("occluded", {n, T}, occluded);
      npz.Finish();
      points[static_cast<std::size_t>(job * split.futures + f)] = n;
    }
  });
  summary.files = static_cast<int>(points.size());
  for (long long n : points) summary.points += n;
  return summary;
}

}  // namespace ft::generator
