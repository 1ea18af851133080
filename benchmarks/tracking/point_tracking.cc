#include "benchmarks/tracking/point_tracking.h"

#include <chrono>
#include <limits>
#include <memory>
#include <tuple>

#include "benchmarks/methods/forecast_method.h"
#include "core/parallel_for.h"
#include "core/query_grid.h"
#include "dataset/scene_files.h"
#include "metrics/point_tracks.h"

namespace ft::benchmarks {

namespace {

// One video's scores under one tracker.
struct VideoScore {
  metrics::TapVidMetrics all, moving;
  bool has_moving = false;
  int moving_points = 0;
  double seconds = 0.0;
};

// The metrics of one tracked video against the truth, over all and over the moving points.
VideoScore ScoreVideo(const TrackOutput& tracked, const float* gt_tracks,
                      const std::uint8_t* gt_visible, const TrackInput& in) {
  const int points = in.grid_y * in.grid_x;
  metrics::PointTrackPair pair;
  pair.gt = {gt_tracks, gt_visible, in.frames, points};
  pair.pred = {tracked.tracks.data(), tracked.visible.data(), in.frames, points};
  std::tie(pair.scale_x, pair.scale_y) = metrics::TapVidScale(in.width, in.height);
  VideoScore s;
  s.all = metrics::ComputeTapVidVideo(pair);
  const std::vector<std::uint8_t> moving =
      metrics::MovingPoints(pair.gt, pair.scale_x, pair.scale_y);
  pair.subset = moving.data();
  for (std::uint8_t m : moving) s.moving_points += m;
  s.has_moving = s.moving_points > 0;
  if (s.has_moving) s.moving = metrics::ComputeTapVidVideo(pair);
  return s;
}

}  // namespace

std::vector<TrackInput> SplitVideos(const EvalSplit& split) {
  std::vector<TrackInput> videos;
  for (const EvalScene& scene : split.scenes) {
    for (int f = 0; f < scene.futures(); ++f) {
      TrackInput v;
      v.split = split.name;
      v.scene_id = scene.id;
      v.future = f;
      v.width = scene.spec.camera.width;
      v.height = scene.spec.camera.height;
      v.frames = scene.frames();
      v.grid_y = scene.grid_y();
      v.grid_x = scene.grid_x();
      v.query = QueryGrid{v.width, v.height, v.grid_x, v.grid_y}.Points();
      videos.push_back(std::move(v));
    }
  }
  return videos;
}

void CheckTrackerInputs(const EvalSplit& split, const std::vector<ResolvedTracker>& trackers) {
  const std::vector<TrackInput> videos = SplitVideos(split);
  for (const ResolvedTracker& t : trackers) {
    for (const TrackInput& v : videos) t.check_input(v);
  }
}

void ScoreTrackers(const dataset::Manifest& manifest, const EvalSplit& split,
                   const std::vector<ResolvedTracker>& trackers, int threads, SplitScore* out) {
  const dataset::SplitEntry& entry = manifest.Split(split.name);
  std::vector<const ResolvedTracker*> run;
  for (const ResolvedTracker& t : trackers) {
    if (t.needs_frames && !entry.has_frames()) {
      out->trackers_not_run.push_back(t.name + ": needs every frame of the true videos; split '" +
                                      split.name + "' kept frames '" +
                                      dataset::FramesKeptName(entry.frames_kept) +
                                      "' (generate it with --frames all)");
    } else {
      run.push_back(&t);
    }
  }
  if (run.empty()) return;

  // the true visibility of every scene, and the scenes' files (for the frames)
  const std::vector<dataset::SceneFiles> files = dataset::SplitScenes(manifest, split.name);
  std::vector<NpyArray> visible;
  for (const dataset::SceneFiles& f : files) visible.push_back(f.ReadVisible());
  const std::vector<TrackInput> videos = SplitVideos(split);
  std::vector<int> scene_of;
  for (std::size_t s = 0; s < split.scenes.size(); ++s) {
    for (int f = 0; f < split.scenes[s].futures(); ++f) scene_of.push_back(static_cast<int>(s));
  }

  // every (tracker, video) on worker threads; each worker owns one tracker per entry
  const std::int64_t n = static_cast<std::int64_t>(videos.size());
  std::vector<VideoScore> scores(static_cast<std::size_t>(n) * run.size());
  using Own = std::vector<std::unique_ptr<PointTracker>>;
  ParallelForEach(
      n * static_cast<std::int64_t>(run.size()), ParallelOptions{threads, false},
      [&](int) { return Own(run.size()); },
      [&](Own& own, std::int64_t k) {
        const std::size_t ti = static_cast<std::size_t>(k / n);
        const std::size_t vi = static_cast<std::size_t>(k % n);
        const auto start = std::chrono::steady_clock::now();
        if (own[ti] == nullptr) own[ti] = run[ti]->make();
        TrackInput in = videos[vi];
        const int s = scene_of[vi];
        std::vector<Image8> frames;
        if (own[ti]->needs_frames()) {
          for (int t = 0; t < in.frames; ++t) frames.push_back(files[s].ReadFrameRgb(in.future, t));
          in.video = &frames;
        }
        const TrackOutput tracked = own[ti]->Track(in);
        const EvalScene& scene = split.scenes[static_cast<std::size_t>(s)];
        const std::int64_t entries = std::int64_t{in.frames} * in.grid_y * in.grid_x;
        VideoScore& score = scores[static_cast<std::size_t>(k)];
        score = ScoreVideo(tracked, scene.tracks.Data<float>() + in.future * entries * 2,
                           visible[s].Data<std::uint8_t>() + in.future * entries, in);
        score.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      });

  // the means over the videos, per tracker
  for (std::size_t ti = 0; ti < run.size(); ++ti) {
    TrackerScore ts;
    ts.name = run[ti]->name;
    ts.description = run[ti]->description;
    ts.external = run[ti]->external;
    std::vector<metrics::TapVidMetrics> all, moving;
    std::int64_t moving_points = 0;
    for (std::int64_t v = 0; v < n; ++v) {
      const VideoScore& s = scores[ti * static_cast<std::size_t>(n) + static_cast<std::size_t>(v)];
      all.push_back(s.all);
      if (s.has_moving) moving.push_back(s.moving);
      moving_points += s.moving_points;
      ts.seconds += s.seconds;
    }
    ts.all = metrics::MeanTapVid(all);
    ts.videos = static_cast<int>(all.size());
    ts.videos_moving = static_cast<int>(moving.size());
    if (!moving.empty()) {
      ts.moving = metrics::MeanTapVid(moving);
    } else {  // no moving point in the split: n/a
      const double nan = std::numeric_limits<double>::quiet_NaN();
      ts.moving.occlusion_accuracy = ts.moving.average_jaccard = nan;
      ts.moving.average_pts_within_thresh = nan;
      ts.moving.pts_within.fill(nan);
      ts.moving.jaccard.fill(nan);
    }
    ts.moving_share = static_cast<double>(moving_points) /
                      (static_cast<double>(n) * videos.front().grid_y * videos.front().grid_x);
    out->trackers.push_back(std::move(ts));
  }
}

}  // namespace ft::benchmarks
