#include "metrics/kappa.h"

#include <vector>

#include "metrics/mse_meant.h"

namespace ft::metrics {

double Kappa(const TrackSetView& set) {
  CheckTrackSet(set, "metrics::Kappa()");
  const std::vector<double> mean = MeanTrajectory(set);
  const std::int64_t n = set.SampleStride();
  // squared deviations from the per-point mean, all frames, samples in order
  double sum = 0.0;
  for (std::int64_t k = 0; k < set.num_samples; ++k) {
    const float* x = set.Sample(k);
    double sample_sum = 0.0;
    for (std::int64_t e = 0; e < n; ++e) {
      const double d = static_cast<double>(x[e]) - mean[e];
      sample_sum += d * d;
    }
    sum += sample_sum;
  }
  return sum / static_cast<double>(set.num_samples * set.num_frames * set.NumPoints());
}

}  // namespace ft::metrics
