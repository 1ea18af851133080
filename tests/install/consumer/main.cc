// Scores a tiny prediction with the installed metric library and checks the values it knows:
// a prediction one pixel off in x and y has Best-of-K 1 px^2, and the truth against itself has
// FVMD 0.
#include <cmath>
#include <cstdio>
#include <vector>

#include "metrics/best_of_k.h"
#include "metrics/fvmd.h"
#include "metrics/track_set.h"

int main() {
  const int k = 4, t = 16, g = 4;
  std::vector<float> gt(k * t * g * g * 2), pred(gt.size());
  for (std::size_t i = 0; i < gt.size(); ++i) {
    const std::size_t sample = i / (t * g * g * 2), frame = i / (g * g * 2) % t;
    gt[i] = static_cast<float>(8.0 * (i % (g * g * 2)) + frame * (1.0 + 0.5 * sample) +
                               0.25 * std::sin(0.7 * i));
    pred[i] = gt[i] + 1.0f;
  }
  const ft::metrics::TrackSetView truth{gt.data(), k, t, g, g}, guess{pred.data(), k, t, g, g};
  const double best = ft::metrics::BestOfK(guess, truth);
  const double fvmd = ft::metrics::Fvmd({truth}, {truth}, ft::metrics::FvmdAccel::kReference, 1);
  std::printf("best_of_k %.6f fvmd(gt, gt) %.3g\n", best, fvmd);
  return std::abs(best - 1.0) < 1e-6 && std::abs(fvmd) < 1e-6 ? 0 : 1;
}
