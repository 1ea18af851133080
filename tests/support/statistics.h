#pragma once
// Goodness-of-fit statistics shared by the distribution tests.
#include <algorithm>
#include <cmath>
#include <vector>

namespace ft::testing {

// Kolmogorov-Smirnov statistic of samples against U[lo, hi].
inline double KsUniform(std::vector<double> x, double lo, double hi) {
  std::sort(x.begin(), x.end());
  double d = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = (x[i] - lo) / (hi - lo);
    d = std::max({d, (i + 1) / n - f, f - i / n});
  }
  return d;
}

// The KS critical value at p = 0.001 for n samples.
inline double KsCritical(std::size_t n) { return 1.95 / std::sqrt(static_cast<double>(n)); }

}  // namespace ft::testing
