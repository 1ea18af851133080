#include "metrics/metric_suite.h"

#include <string>

#include "core/error.h"
#include "core/parallel_for.h"
#include "metrics/best_of_k.h"
#include "metrics/energy_distance.h"
#include "metrics/fvmd.h"
#include "metrics/kappa.h"
#include "metrics/lrtl.h"
#include "metrics/mse_mean.h"
#include "metrics/mse_meant.h"
#include "metrics/mse_min.h"
#include "metrics/pairwise_mse.h"

namespace ft::metrics {
namespace {

// Per-scene values, reduced in scene order at the end.
struct SceneValues {
  double best_of_k = 0.0, mse_min = 0.0, mse_mean = 0.0, mse_meant = 0.0;
  double kappa = 0.0, kappa_gt = 0.0;
  double energy_distance = 0.0;
  std::vector<LrtlValue> lrtl;
};

// The scenes' views, over clamped copies (kept in `storage`) when the options clip.
std::vector<SceneTracks> ClippedScenes(const std::vector<SceneTracks>& scenes,
                                       const MetricSuiteOptions& options,
                                       std::vector<std::vector<float>>* storage) {
  if (!options.clip) return scenes;
  std::vector<SceneTracks> out = scenes;
  storage->resize(scenes.size() * 2);
  ParallelFor(static_cast<std::int64_t>(scenes.size()), ResolveThreads(options.threads),
              [&](std::int64_t s) {
                std::vector<float>& pred = (*storage)[2 * s];
                std::vector<float>& gt = (*storage)[2 * s + 1];
                pred = ClampedCopy(scenes[s].pred, *options.clip);
                gt = ClampedCopy(scenes[s].gt, *options.clip);
                out[s].pred.data = pred.data();
                out[s].gt.data = gt.data();
              });
  return out;
}

}  // namespace

MetricSuiteResult ComputeMetricSuite(const std::vector<SceneTracks>& given,
                                     const MetricSuiteOptions& options,
                                     std::vector<MetricSuiteResult>* per_scene) {
  if (given.empty()) throw InputError("metrics::ComputeMetricSuite(): no scenes");
  std::vector<std::vector<float>> clipped;
  const std::vector<SceneTracks> scenes = ClippedScenes(given, options, &clipped);
  const bool with_objects = scenes[0].objects != nullptr;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    if ((scenes[s].objects != nullptr) != with_objects) {
      throw InputError(
          "metrics::ComputeMetricSuite(): objects given for some "
          "scenes but not for scene " +
          std::to_string(s));
    }
  }
  const int threads = ResolveThreads(options.threads);
  const std::int64_t num_scenes = static_cast<std::int64_t>(scenes.size());

  // FVMD and FVMD(S) from one feature pass (also checks shapes)
  std::vector<TrackSetView> pred, gt;
  for (const SceneTracks& scene : scenes) {
    pred.push_back(scene.pred);
    gt.push_back(scene.gt);
  }
  FvmdOptions fvmd_options;
  fvmd_options.accel = options.accel;
  fvmd_options.threads = threads;
  const FvmdResult fvmd = ComputeFvmd(pred, gt, fvmd_options);

  // per scene: the MSE aggregations from one K_pred x K_gt matrix, then the cheaper metrics;
  // one scene per task
  std::vector<SceneValues> values(static_cast<std::size_t>(num_scenes));
  ParallelFor(num_scenes, threads, [&](std::int64_t s) {
    SceneValues& v = values[static_cast<std::size_t>(s)];
    const PairwiseMse pairwise = ComputePairwiseMse(pred[s], gt[s], 1);
    v.best_of_k = BestOfK(pairwise);
    v.mse_min = MseMin(pairwise);
    v.mse_mean = MseMean(pairwise);
    v.energy_distance = EnergyDistance(pairwise, ComputeSelfPairwiseMse(pred[s], 1),
                                       ComputeSelfPairwiseMse(gt[s], 1));
    v.mse_meant = MseMeanT(pred[s], gt[s], 1);
    v.kappa = Kappa(pred[s]);
    v.kappa_gt = Kappa(gt[s]);
    if (with_objects) v.lrtl = LrtlValues(pred[s], scenes[s].objects, 1);
  });

  if (per_scene) {
    per_scene->assign(values.size(), MetricSuiteResult{});
    for (std::size_t s = 0; s < values.size(); ++s) {
      const SceneValues& v = values[s];
      MetricSuiteResult& r = (*per_scene)[s];
      r.fvmd = r.fvmd_s = fvmd.per_scene[s];
      r.best_of_k = v.best_of_k;
      r.mse_min = v.mse_min;
      r.mse_mean = v.mse_mean;
      r.mse_meant = v.mse_meant;
      r.kappa = v.kappa;
      r.kappa_gt = v.kappa_gt;
      r.energy_distance = v.energy_distance;
      if (with_objects) {
        double sum = 0.0;
        for (const LrtlValue& l : v.lrtl) sum += l.value;
        r.lrtl_count = static_cast<std::int64_t>(v.lrtl.size());
        r.lrtl = r.lrtl_count > 0 ? sum / static_cast<double>(r.lrtl_count)
                                  : std::numeric_limits<double>::quiet_NaN();
      }
    }
  }

  // reduce in scene order
  MetricSuiteResult result;
  result.fvmd = fvmd.fvmd;
  result.fvmd_s = fvmd.fvmd_s;
  double best = 0.0, cover = 0.0, mean = 0.0, meant = 0.0, kappa = 0.0, kappa_gt = 0.0;
  double lrtl_sum = 0.0, energy = 0.0;
  for (const SceneValues& v : values) {
    energy += v.energy_distance;
    best += v.best_of_k;
    cover += v.mse_min;
    mean += v.mse_mean;
    meant += v.mse_meant;
    kappa += v.kappa;
    kappa_gt += v.kappa_gt;
    for (const LrtlValue& l : v.lrtl) lrtl_sum += l.value;
    result.lrtl_count += static_cast<std::int64_t>(v.lrtl.size());
  }
  const double n = static_cast<double>(num_scenes);
  result.best_of_k = best / n;
  result.mse_min = cover / n;
  result.mse_mean = mean / n;
  result.mse_meant = meant / n;
  result.kappa = kappa / n;
  result.kappa_gt = kappa_gt / n;
  result.energy_distance = energy / n;
  if (with_objects) {
    result.lrtl = result.lrtl_count > 0 ? lrtl_sum / static_cast<double>(result.lrtl_count)
                                        : std::numeric_limits<double>::quiet_NaN();
  }
  return result;
}

}  // namespace ft::metrics
