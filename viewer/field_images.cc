#include "viewer/field_images.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "generator/flow_colours.h"

namespace ft::viewer {

FieldImage DepthImage(const NpyArray& depth) {
  FT_CHECK(depth.shape.size() == 3);
  const int t = static_cast<int>(depth.shape[0]), h = static_cast<int>(depth.shape[1]),
            w = static_cast<int>(depth.shape[2]);
  const float* d = depth.Data<float>();
  const std::size_t n = static_cast<std::size_t>(t) * h * w;
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isfinite(d[i]) && d[i] > 0) {
      lo = std::min<double>(lo, d[i]);
      hi = std::max<double>(hi, d[i]);
    }
  }
  FieldImage out;
  out.image = Image8{w, t * h, 1, std::vector<std::uint8_t>(n, 0)};
  if (hi == 0) return out;  // nothing hit anywhere
  out.lo = lo;
  out.hi = hi;
  // inverse depth from 1 / lo (255) to 1 / hi (32)
  const double near = 1.0 / lo, far = 1.0 / hi, span = near > far ? near - far : 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(d[i]) || d[i] <= 0) continue;
    const double s = (1.0 / d[i] - far) / span;
    out.image.pixels[i] =
        static_cast<std::uint8_t>(std::lround(32 + 223 * std::clamp(s, 0.0, 1.0)));
  }
  return out;
}

FieldImage FlowImage(const NpyArray& flow) {
  FT_CHECK(flow.shape.size() == 4 && flow.shape[3] == 2);
  const int t = static_cast<int>(flow.shape[0]), h = static_cast<int>(flow.shape[1]),
            w = static_cast<int>(flow.shape[2]);
  const float* f = flow.Data<float>();
  const std::size_t per_frame = static_cast<std::size_t>(h) * w;
  FieldImage out;
  out.hi = generator::MaxFlowMagnitude(f, per_frame * t);
  out.image = Image8{w, t * h, 3, {}};
  out.image.pixels.reserve(per_frame * t * 3);
  for (int k = 0; k < t; ++k) {
    const Image8 frame = generator::FlowToRgb(f + per_frame * 2 * k, w, h, out.hi);
    out.image.pixels.insert(out.image.pixels.end(), frame.pixels.begin(), frame.pixels.end());
  }
  return out;
}

}  // namespace ft::viewer
