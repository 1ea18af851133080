#pragma once
// Test-only track grids: owned storage with a TrackSetView, and small deterministic
// generators (random walks, constant velocity, affine motion).
#include <cmath>
#include <cstdint>
#include <vector>

#include "metrics/track_set.h"

namespace ft::metrics::testing {

// Owned [K, T, Gy, Gx, 2] float32 tracks.
class Tracks {
 public:
  Tracks(std::int64_t k, std::int64_t t, std::int64_t gh, std::int64_t gw)
      : k_(k), t_(t), gh_(gh), gw_(gw), data_(static_cast<std::size_t>(k * t * gh * gw * 2)) {}

  float& At(std::int64_t k, std::int64_t t, std::int64_t gy, std::int64_t gx, int c) {
    return data_[static_cast<std::size_t>((((k * t_ + t) * gh_ + gy) * gw_ + gx) * 2 + c)];
  }
  TrackSetView View() const { return {data_.data(), k_, t_, gh_, gw_}; }
  std::vector<float>& Data() { return data_; }
  std::int64_t K() const { return k_; }
  std::int64_t T() const { return t_; }
  std::int64_t Gy() const { return gh_; }
  std::int64_t Gx() const { return gw_; }

 private:
  std::int64_t k_, t_, gh_, gw_;
  std::vector<float> data_;
};

// A tiny deterministic generator (SplitMix64 + Box-Muller), identical on every platform.
class TestRng {
 public:
  explicit TestRng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double Uniform() { return (Next() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1)
  double Normal() {
    const double u1 = 1.0 - Uniform(), u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  std::uint64_t state_;
};

// Grid point (gy, gx) at frame 0: spread over a 256 x 256 image at integer pixels (so that
// dyadic motions stay exact in float32).
inline double GridX(std::int64_t gx, std::int64_t gw) {
  return 16.0 + std::floor(224.0 / static_cast<double>(gw > 1 ? gw - 1 : 1)) * gx;
}
inline double GridY(std::int64_t gy, std::int64_t gh) { return GridX(gy, gh); }

// Every point starts on the grid and follows its own velocity random walk
// (v += N(0, sigma^2) per frame): smooth but diverse motion.
inline Tracks RandomWalkTracks(std::int64_t k, std::int64_t t, std::int64_t gh, std::int64_t gw,
                               std::uint64_t seed, double sigma = 1.0) {
  Tracks tracks(k, t, gh, gw);
  TestRng rng(seed);
  for (std::int64_t s = 0; s < k; ++s) {
    for (std::int64_t gy = 0; gy < gh; ++gy) {
      for (std::int64_t gx = 0; gx < gw; ++gx) {
        double x = GridX(gx, gw), y = GridY(gy, gh), vx = 0.0, vy = 0.0;
        for (std::int64_t f = 0; f < t; ++f) {
          if (f > 0) {
            vx += sigma * rng.Normal();
            vy += sigma * rng.Normal();
            x += vx;
            y += vy;
          }
          tracks.At(s, f, gy, gx, 0) = static_cast<float>(x);
          tracks.At(s, f, gy, gx, 1) = static_cast<float>(y);
        }
      }
    }
  }
  return tracks;
}

// Every point moves by (vx, vy) pixels per frame from its grid position (exact in float32
// when vx, vy are multiples of 1/64 and the tracks stay within a few hundred pixels).
inline Tracks ConstantVelocityTracks(std::int64_t k, std::int64_t t, std::int64_t gh,
                                     std::int64_t gw, double vx, double vy) {
  Tracks tracks(k, t, gh, gw);
  for (std::int64_t s = 0; s < k; ++s) {
    for (std::int64_t f = 0; f < t; ++f) {
      for (std::int64_t gy = 0; gy < gh; ++gy) {
        for (std::int64_t gx = 0; gx < gw; ++gx) {
          tracks.At(s, f, gy, gx, 0) = static_cast<float>(GridX(gx, gw) + vx * f);
          tracks.At(s, f, gy, gx, 1) = static_cast<float>(GridY(gy, gh) + vy * f);
        }
      }
    }
  }
  return tracks;
}

}  // namespace ft::metrics::testing
