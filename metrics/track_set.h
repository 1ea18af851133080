#pragma once
// Non-owning views of the arrays the metrics read: track grids and object maps.
//
// A track set holds K samples (futures) of one scene. Each sample is a track grid
// X[t, gy, gx] = (x, y) in pixels at the dataset resolution, t = 0..T-1 (frame 0 is the
// conditioning frame where every track starts at its query point). The memory layout is
// the one `run-benchmark score` reads from .npy files: float32, C order, [K, T, Gy, Gx, 2],
// x before y. The view never copies or owns the data; the caller keeps it alive.
#include <cstdint>

namespace ft::metrics {

struct TrackSetView {
  const float* data = nullptr;   // [K, T, Gy, Gx, 2] float32, C order, pixels
  std::int64_t num_samples = 0;  // K
  std::int64_t num_frames = 0;   // T
  std::int64_t grid_h = 0;       // Gy (grid rows)
  std::int64_t grid_w = 0;       // Gx (grid columns)

  // Grid points per frame, Gy * Gx.
  std::int64_t NumPoints() const { return grid_h * grid_w; }
  // Floats in one frame of one sample, Gy * Gx * 2.
  std::int64_t FrameStride() const { return NumPoints() * 2; }
  // Floats in one sample, T * Gy * Gx * 2.
  std::int64_t SampleStride() const { return num_frames * FrameStride(); }
  // Floats in the whole set, K * T * Gy * Gx * 2.
  std::int64_t NumFloats() const { return num_samples * SampleStride(); }
  // First float of sample k.
  const float* Sample(std::int64_t k) const { return data + k * SampleStride(); }
  // First float of frame t of sample k: Gy * Gx interleaved (x, y) pairs, row-major grid.
  const float* Frame(std::int64_t k, std::int64_t t) const {
    return data + k * SampleStride() + t * FrameStride();
  }
};

// Throws ft::InputError naming `what` (e.g. "metrics::BestOfK(): pred") if `set` has a
// null pointer, a non-positive dimension, or fewer than `min_frames` frames / `min_samples`
// samples. Library contract checks; input files are validated by their loaders.
void CheckTrackSet(const TrackSetView& set, const char* what, std::int64_t min_samples = 1,
                   std::int64_t min_frames = 1);

// Throws ft::InputError unless `a` and `b` have the same T, Gy and Gx (K may differ).
void CheckSameGrid(const TrackSetView& a, const TrackSetView& b, const char* what);

}  // namespace ft::metrics
