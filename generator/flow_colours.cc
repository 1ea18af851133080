#include "generator/flow_colours.h"

#include <algorithm>
#include <cmath>

namespace ft::generator {

Image8 FlowToRgb(const float* flow, int width, int height, double max_magnitude) {
  Image8 image{width, height, 3,
               std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 3, 0)};
  for (std::size_t k = 0; k < static_cast<std::size_t>(width) * height; ++k) {
    const float* f = flow + 2 * k;
    std::uint8_t* px = image.pixels.data() + 3 * k;
    if (!std::isfinite(f[0]) || !std::isfinite(f[1])) continue;  // black
    // hue quantised to 180 steps and saturation to 255, value full
    const double angle = std::atan2(f[1], f[0]);  // -pi .. pi
    const int hue = static_cast<int>(std::fmod((angle + M_PI) / (2 * M_PI) * 180, 180));
    const double s =
        std::lround(255 * std::min(1.0, std::hypot(f[0], f[1]) / max_magnitude)) / 255.0;
    const double h6 = hue / 30.0;  // 0 .. 6
    const int sector = std::min(5, static_cast<int>(h6));
    const double frac = h6 - sector;
    const double v = 255, p = v * (1 - s), q = v * (1 - s * frac), t = v * (1 - s * (1 - frac));
    const double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
    for (int c = 0; c < 3; ++c) px[c] = static_cast<std::uint8_t>(std::lround(rgb[sector][c]));
  }
  return image;
}

double MaxFlowMagnitude(const float* flow, std::size_t count) {
  double m = 1.0;
  for (std::size_t k = 0; k < count; ++k) {
    const double v = std::hypot(flow[2 * k], flow[2 * k + 1]);
    if (std::isfinite(v)) m = std::max(m, v);
  }
  return m;
}

}  // namespace ft::generator
