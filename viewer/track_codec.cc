#include "viewer/track_codec.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "metrics/clip_window.h"

namespace ft::viewer {

int TrackQuantumShift(int width, int height) {
  FT_CHECK(width > 0 && height > 0);
  const double largest = 2.0 * std::max(width, height);  // |coordinate| after the clamp
  int shift = 6;
  while (shift > 0 && largest * std::ldexp(1.0, shift) > 32767.0) --shift;
  return shift;
}

std::string QuantiseTracks(const float* xy, std::size_t values, int width, int height, int shift) {
  FT_CHECK(values % 2 == 0);
  const metrics::ClipWindow window = metrics::ClipWindow::Frame(width, height);
  const double scale = std::ldexp(1.0, shift);
  std::string bytes(values * 2, '\0');
  for (std::size_t i = 0; i < values; ++i) {
    const bool is_x = i % 2 == 0;
    const float lo = is_x ? window.x_lo : window.y_lo, hi = is_x ? window.x_hi : window.y_hi;
    const long q = std::lround(std::clamp(xy[i], lo, hi) * scale);
    FT_CHECK(q >= -32768 && q <= 32767);
    const auto u = static_cast<std::uint16_t>(static_cast<std::int16_t>(q));
    bytes[2 * i] = static_cast<char>(u & 0xff);
    bytes[2 * i + 1] = static_cast<char>(u >> 8);
  }
  return bytes;
}

std::string PackBits(const std::uint8_t* flags, std::size_t n) {
  std::string bytes((n + 7) / 8, '\0');
  for (std::size_t i = 0; i < n; ++i) {
    if (flags[i] != 0) bytes[i / 8] = static_cast<char>(bytes[i / 8] | (1 << (i % 8)));
  }
  return bytes;
}

}  // namespace ft::viewer
