#include "metrics/bootstrap.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/rng.h"

namespace ft::metrics {

SceneBootstrap::SceneBootstrap(std::int64_t num_scenes, int resamples, std::uint64_t seed)
    : num_scenes_(num_scenes), resamples_(resamples) {
  if (num_scenes < 1 || resamples < 1) {
    throw InputError("metrics::SceneBootstrap(): expected at least one scene and one resample");
  }
  counts_.assign(static_cast<std::size_t>(num_scenes * resamples), 0);
  for (int b = 0; b < resamples; ++b) {
    Rng rng(DeriveSeed(seed, static_cast<std::uint64_t>(b)));
    std::uint32_t* row = counts_.data() + static_cast<std::size_t>(b) * num_scenes;
    for (std::int64_t i = 0; i < num_scenes; ++i) ++row[rng.UniformInt(0, num_scenes - 1)];
  }
}

std::vector<double> SceneBootstrap::Means(const std::vector<double>& values,
                                          const std::vector<double>* weights) const {
  if (static_cast<std::int64_t>(values.size()) != num_scenes_ ||
      (weights != nullptr && weights->size() != values.size())) {
    throw InputError("metrics::SceneBootstrap::Means(): expected one value per scene");
  }
  std::vector<double> means(static_cast<std::size_t>(resamples_));
  for (int b = 0; b < resamples_; ++b) {
    double sum = 0.0, weight = 0.0;
    // a scene drawn n times is added n times, so that resamples of equal values sum alike
    for (std::int64_t s = 0; s < num_scenes_; ++s) {
      const double w = weights ? (*weights)[static_cast<std::size_t>(s)] : 1.0;
      if (w == 0.0) continue;
      for (std::uint32_t n = Count(b, s); n > 0; --n) {
        sum += w * values[static_cast<std::size_t>(s)];
        weight += w;
      }
    }
    means[static_cast<std::size_t>(b)] =
        weight > 0.0 ? sum / weight : std::numeric_limits<double>::quiet_NaN();
  }
  return means;
}

Interval PercentileInterval(std::vector<double> statistics, double level) {
  if (!(level > 0.0 && level < 1.0)) {
    throw InputError("metrics::PercentileInterval(): expected 0 < level < 1");
  }
  statistics.erase(std::remove_if(statistics.begin(), statistics.end(),
                                  [](double v) { return !std::isfinite(v); }),
                   statistics.end());
  Interval out;
  if (statistics.empty()) return out;
  std::sort(statistics.begin(), statistics.end());
  const auto quantile = [&](double q) {
    const double rank = q * static_cast<double>(statistics.size() - 1);
    const std::size_t i = static_cast<std::size_t>(std::floor(rank));
    if (i + 1 >= statistics.size()) return statistics.back();
    const double a = statistics[i], b = statistics[i + 1];
    // equal neighbours give exactly their value (an interval of identical values is a point)
    return a == b ? a : a + (rank - static_cast<double>(i)) * (b - a);
  };
  out.lo = quantile((1.0 - level) / 2.0);
  out.hi = quantile((1.0 + level) / 2.0);
  return out;
}

}  // namespace ft::metrics
