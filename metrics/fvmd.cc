#include "metrics/fvmd.h"

#include <algorithm>
#include <mutex>
#include <string>

#include "core/error.h"
#include "core/parallel_for.h"
#include "metrics/frechet_distance.h"

namespace ft::metrics {

FvmdResult ComputeFvmd(const std::vector<TrackSetView>& pred, const std::vector<TrackSetView>& gt,
                       const FvmdOptions& options) {
  // contract: matching scenes, enough clips on every side that is compared
  const std::int64_t num_scenes = static_cast<std::int64_t>(pred.size());
  if (num_scenes == 0 || gt.size() != pred.size()) {
    throw InputError("metrics::ComputeFvmd(): " + std::to_string(pred.size()) + " predicted and " +
                     std::to_string(gt.size()) +
                     " ground-truth scenes (need the same, at least 1)");
  }
  std::int64_t pred_rows = 0, gt_rows = 0;
  for (std::int64_t s = 0; s < num_scenes; ++s) {
    CheckTrackSet(pred[s], "metrics::ComputeFvmd(): pred", 1, kFvmdClipFrames);
    CheckTrackSet(gt[s], "metrics::ComputeFvmd(): gt", 1, kFvmdClipFrames);
    CheckSameGrid(pred[s], gt[s], "metrics::ComputeFvmd()");
    CheckSameGrid(pred[s], pred[0], "metrics::ComputeFvmd(): scenes");
    const std::int64_t clips = FvmdClipsPerSample(pred[s].num_frames);
    if (options.per_scene && (pred[s].num_samples * clips < 2 || gt[s].num_samples * clips < 2)) {
      throw InputError("metrics::ComputeFvmd(): scene " + std::to_string(s) +
                       " has fewer than 2 clips on one side (K * (T - 15) < 2)");
    }
    pred_rows += pred[s].num_samples * clips;
    gt_rows += gt[s].num_samples * clips;
  }
  if (pred_rows < 2 || gt_rows < 2) {
    throw InputError("metrics::ComputeFvmd(): fewer than 2 clips in total on one side");
  }

  FvmdResult result;
  if (!options.global && !options.per_scene) return result;
  const int threads = ResolveThreads(options.threads);
  const int null_dims = FvmdCompactNullDims(options.accel);
  const std::int64_t dims = kFvmdFeatureDim - null_dims;
  if (options.per_scene) result.per_scene.assign(static_cast<std::size_t>(num_scenes), 0.0);

  // fvmd from pooled moments (merged in scene order), or, when all clips together are fewer
  // than the feature dimension, from the kept features themselves (the exact low-rank route)
  const bool keep_all = options.global && pred_rows + gt_rows < dims;
  const auto small = [&](std::int64_t s) {
    const std::int64_t clips = FvmdClipsPerSample(pred[s].num_frames);
    return (pred[s].num_samples + gt[s].num_samples) * clips < dims;
  };
  const auto needs_moments = [&](std::int64_t s) {
    return (options.global && !keep_all) || (options.per_scene && !small(s));
  };
  const auto needs_features = [&](std::int64_t s) {
    return keep_all || (options.per_scene && small(s));
  };

  // one task per (scene, side): features, then moments; the task that completes a scene's
  // second side computes its FD and merges finished scenes into the pooled moments strictly in
  // scene order. No barriers, and at most a few scenes' moments are alive at once.
  struct SceneSlot {
    FeatureMatrix features[2];
    FeatureMoments moments[2];
    int sides_done = 0;
    bool finished = false;
  };
  std::vector<SceneSlot> slots(static_cast<std::size_t>(num_scenes));
  std::mutex mutex;
  std::int64_t next_merge = 0;
  FeatureMoments pooled_pred, pooled_gt;
  std::vector<FeatureMatrix> kept_pred, kept_gt;

  ParallelFor(2 * num_scenes, threads, [&](std::int64_t task) {
    const std::int64_t s = task / 2;
    const int side = static_cast<int>(task % 2);  // 0: pred, 1: gt
    SceneSlot& slot = slots[static_cast<std::size_t>(s)];
    FeatureMatrix features = FvmdCompactFeatures(side == 0 ? pred[s] : gt[s], options.accel, 1);
    FeatureMoments moments;
    if (needs_moments(s)) moments = ComputeMoments(features);
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (needs_features(s)) slot.features[side] = std::move(features);
      slot.moments[side] = std::move(moments);
      if (++slot.sides_done < 2) return;
    }

    // both sides are in: this scene's FD (the other task is done with the slot)
    if (options.per_scene) {
      result.per_scene[s] = small(s)
                                ? FrechetDistance(slot.features[0], slot.features[1], null_dims)
                                : FrechetDistance(slot.moments[0], slot.moments[1], null_dims);
    }

    // pool every finished scene that is next in order
    std::lock_guard<std::mutex> lock(mutex);
    slot.finished = true;
    while (next_merge < num_scenes && slots[static_cast<std::size_t>(next_merge)].finished) {
      SceneSlot& done = slots[static_cast<std::size_t>(next_merge)];
      if (keep_all) {
        kept_pred.push_back(std::move(done.features[0]));
        kept_gt.push_back(std::move(done.features[1]));
      } else if (options.global) {
        MergeMoments(done.moments[0], &pooled_pred);
        MergeMoments(done.moments[1], &pooled_gt);
      }
      done = SceneSlot{};  // free its memory
      done.finished = true;
      ++next_merge;
    }
  });

  // aggregates: the pooled FD, the scene mean in scene order
  if (options.global && keep_all) {
    const auto stack = [](const std::vector<FeatureMatrix>& parts) {
      Eigen::Index rows = 0;
      for (const FeatureMatrix& p : parts) rows += p.rows();
      FeatureMatrix all(rows, parts[0].cols());
      Eigen::Index at = 0;
      for (const FeatureMatrix& p : parts) {
        all.middleRows(at, p.rows()) = p;
        at += p.rows();
      }
      return all;
    };
    result.fvmd = FrechetDistance(stack(kept_pred), stack(kept_gt), null_dims);
  } else if (options.global) {
    result.fvmd = FrechetDistance(pooled_pred, pooled_gt, null_dims);
  }
  if (options.per_scene) {
    double sum = 0.0;
    for (double v : result.per_scene) sum += v;
    result.fvmd_s = sum / static_cast<double>(num_scenes);
  }
  return result;
}

namespace {

// The options that compute only fvmd (global) or only fvmd_s.
FvmdOptions OneOf(bool global, FvmdAccel accel, int threads) {
  FvmdOptions options;
  options.accel = accel;
  options.threads = threads;
  options.global = global;
  options.per_scene = !global;
  return options;
}

}  // namespace

double Fvmd(const std::vector<TrackSetView>& pred, const std::vector<TrackSetView>& gt,
            FvmdAccel accel, int threads) {
  return ComputeFvmd(pred, gt, OneOf(true, accel, threads)).fvmd;
}

double FvmdS(const std::vector<TrackSetView>& pred, const std::vector<TrackSetView>& gt,
             FvmdAccel accel, int threads) {
  return ComputeFvmd(pred, gt, OneOf(false, accel, threads)).fvmd_s;
}

}  // namespace ft::metrics
