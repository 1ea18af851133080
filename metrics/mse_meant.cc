#include "metrics/mse_meant.h"

#include "core/parallel_for.h"

namespace ft::metrics {

std::vector<double> MeanTrajectory(const TrackSetView& set) {
  CheckTrackSet(set, "metrics::MeanTrajectory()");
  const std::int64_t n = set.SampleStride();
  std::vector<double> mean(static_cast<std::size_t>(n), 0.0);
  for (std::int64_t k = 0; k < set.num_samples; ++k) {
    const float* x = set.Sample(k);
    for (std::int64_t e = 0; e < n; ++e) mean[e] += static_cast<double>(x[e]);
  }
  const double inv = 1.0 / static_cast<double>(set.num_samples);
  for (double& v : mean) v *= inv;
  return mean;
}

double MseMeanT(const TrackSetView& pred, const TrackSetView& gt, int threads) {
  CheckTrackSet(pred, "metrics::MseMeanT(): pred", 1, 2);
  CheckTrackSet(gt, "metrics::MseMeanT(): gt", 1, 2);
  CheckSameGrid(pred, gt, "metrics::MseMeanT()");
  const std::vector<double> mean = MeanTrajectory(pred);

  // per true future: squared distance to the mean trajectory over frames t >= 1
  const std::int64_t offset = gt.FrameStride();
  const std::int64_t n = gt.SampleStride();
  std::vector<double> per_gt(static_cast<std::size_t>(gt.num_samples), 0.0);
  ParallelFor(gt.num_samples, threads, [&](std::int64_t j) {
    const float* g = gt.Sample(j);
    double sum = 0.0;
    for (std::int64_t e = offset; e < n; ++e) {
      const double d = mean[e] - static_cast<double>(g[e]);
      sum += d * d;
    }
    per_gt[j] = sum / static_cast<double>((gt.num_frames - 1) * gt.NumPoints());
  });
  double sum = 0.0;
  for (double v : per_gt) sum += v;
  return sum / static_cast<double>(gt.num_samples);
}

}  // namespace ft::metrics
