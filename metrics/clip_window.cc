#include "metrics/clip_window.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace ft::metrics {

ClipWindow ClipWindow::Frame(int width, int height, double margin) {
  if (width < 1 || height < 1 || !std::isfinite(margin) || margin < 0) {
    throw InputError(
        "metrics::ClipWindow::Frame(): expected a positive frame size and a margin >= 0");
  }
  ClipWindow w;
  w.x_lo = static_cast<float>(-margin * width);
  w.x_hi = static_cast<float>((1.0 + margin) * width);
  w.y_lo = static_cast<float>(-margin * height);
  w.y_hi = static_cast<float>((1.0 + margin) * height);
  return w;
}

std::vector<float> ClampedCopy(const TrackSetView& set, const ClipWindow& window) {
  CheckTrackSet(set, "metrics::ClampedCopy()");
  std::vector<float> out(set.data, set.data + set.NumFloats());
  for (std::size_t i = 0; i + 1 < out.size(); i += 2) {
    out[i] = std::clamp(out[i], window.x_lo, window.x_hi);
    out[i + 1] = std::clamp(out[i + 1], window.y_lo, window.y_hi);
  }
  return out;
}

}  // namespace ft::metrics
