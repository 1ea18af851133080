#pragma once
// Confidence intervals from a seeded bootstrap over scenes (docs/metrics.md, "Confidence
// intervals"): the scenes of a split are drawn with replacement, as many as there are, B times;
// a metric's statistic is recomputed on each resample, and the central 95 % of the B values is
// the interval (the percentile bootstrap). Resample b draws its scenes from the generator
// seeded with DeriveSeed(seed, b) (core/rng.h), so the same seed gives the same intervals on
// every run, thread count and machine; methods scored on the same split share the resamples,
// which makes their differences paired.
#include <cstdint>
#include <limits>
#include <vector>

namespace ft::metrics {

inline constexpr int kBootstrapResamples = 1000;
inline constexpr std::uint64_t kBootstrapSeed = 20260;
inline constexpr double kBootstrapLevel = 0.95;

// A closed interval; NaN bounds where it does not exist.
struct Interval {
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
};

class SceneBootstrap {
 public:
  // `resamples` resamples of `num_scenes` scenes (both >= 1). Throws ft::InputError.
  explicit SceneBootstrap(std::int64_t num_scenes, int resamples = kBootstrapResamples,
                          std::uint64_t seed = kBootstrapSeed);

  std::int64_t num_scenes() const { return num_scenes_; }
  int resamples() const { return resamples_; }
  // How often resample b drew scene s.
  std::uint32_t Count(int b, std::int64_t s) const {
    return counts_[static_cast<std::size_t>(b * num_scenes_ + s)];
  }

  // Per resample, the weighted mean of the per-scene `values`:
  //   sum_s count(b, s) w_s v_s / sum_s count(b, s) w_s,
  // with w_s = 1 without `weights` (then the plain mean over the drawn scenes). Scenes of weight
  // 0 are left out (their value may be NaN); a resample with no weight gives NaN. Sums run in
  // scene order.
  std::vector<double> Means(const std::vector<double>& values,
                            const std::vector<double>* weights = nullptr) const;

 private:
  std::int64_t num_scenes_;
  int resamples_;
  std::vector<std::uint32_t> counts_;  // [resamples, num_scenes]
};

// The central `level` interval of `statistics` (NaNs left out): the (1 - level) / 2 and
// (1 + level) / 2 quantiles, each interpolated linearly between the neighbouring order
// statistics (at rank q (n - 1)). NaN bounds when no value is finite.
Interval PercentileInterval(std::vector<double> statistics, double level = kBootstrapLevel);

}  // namespace ft::metrics
