// Scores a tiny prediction with the installed metric library and checks what it knows: a
// prediction one pixel off in x and in y has Best-of-K 2 px^2 (the squared distance of every
// point, docs/metrics.md), and a prediction that never moves is further from the truth in FVMD
// than the truth itself.
#include <cmath>
#include <cstdio>
#include <vector>

#include "metrics/best_of_k.h"
#include "metrics/fvmd.h"
#include "metrics/track_set.h"

int main() {
  const int k = 4, t = 16, g = 4;
  std::vector<float> gt(k * t * g * g * 2), pred(gt.size()), still(gt.size());
  for (std::size_t i = 0; i < gt.size(); ++i) {
    const std::size_t sample = i / (t * g * g * 2), frame = i / (g * g * 2) % t;
    gt[i] = static_cast<float>(8.0 * (i % (g * g * 2)) + frame * (1.0 + 0.5 * sample) +
                               0.25 * std::sin(0.7 * i));
    pred[i] = gt[i] + 1.0f;
  }
  for (std::size_t i = 0; i < gt.size(); ++i) {  // every frame is its sample's frame 0
    const std::size_t per_frame = g * g * 2, per_sample = t * per_frame;
    still[i] = gt[i / per_sample * per_sample + i % per_frame];
  }
  const ft::metrics::TrackSetView truth{gt.data(), k, t, g, g}, guess{pred.data(), k, t, g, g},
      frozen{still.data(), k, t, g, g};
  const double best = ft::metrics::BestOfK(guess, truth);
  const auto accel = ft::metrics::FvmdAccel::kReference;
  const double fvmd_self = ft::metrics::Fvmd({truth}, {truth}, accel, 1);
  const double fvmd_still = ft::metrics::Fvmd({frozen}, {truth}, accel, 1);
  std::printf("best_of_k %.6f fvmd(gt, gt) %.4g fvmd(still, gt) %.4g\n", best, fvmd_self,
              fvmd_still);
  const bool ok =
      std::abs(best - 2.0) < 1e-6 && std::isfinite(fvmd_self) && fvmd_still > fvmd_self + 1.0;
  return ok ? 0 : 1;
}
