#include "metrics/fvmd_features.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/parallel_for.h"

namespace ft::metrics {
namespace {

constexpr double kPi = 3.14159265358979323846;  // the double nearest pi, as numpy.pi
constexpr double kBinWidth = 2.0 * kPi / kFvmdAngleBins;
// Relative distance from a bin edge below which the exact formulas are evaluated.
constexpr double kEdgeTolerance = 1e-9;

// Per-frame vote histograms of one sample, in integer eighths: counts[g * 128 + cell * 8 + bin]
// is the summed vote weight (x 8) of the field at global frame g over one cell.
using FrameCounts = std::vector<std::int32_t>;

// Cell index (cell row * 4 + cell column) of each grid point, or -1 where cropped.
std::vector<int> CellOfPoint(std::int64_t grid_h, std::int64_t grid_w) {
  const std::int64_t cell_h = grid_h / kFvmdCellsPerAxis;
  const std::int64_t cell_w = grid_w / kFvmdCellsPerAxis;
  std::vector<int> cell(static_cast<std::size_t>(grid_h * grid_w), -1);
  for (std::int64_t gy = 0; gy < kFvmdCellsPerAxis * cell_h; ++gy) {
    for (std::int64_t gx = 0; gx < kFvmdCellsPerAxis * cell_w; ++gx) {
      cell[static_cast<std::size_t>(gy * grid_w + gx)] =
          static_cast<int>((gy / cell_h) * kFvmdCellsPerAxis + gx / cell_w);
    }
  }
  return cell;
}

// Adds one vote per grid point of the field f[p] = (fx, fy) to counts (128 entries).
template <typename FieldFn>
void VoteFrame(std::int64_t num_points, const std::vector<int>& cell_of, FieldFn field,
               std::int32_t* counts) {
  for (std::int64_t p = 0; p < num_points; ++p) {
    const int cell = cell_of[static_cast<std::size_t>(p)];
    if (cell < 0) continue;
    double fx, fy;
    field(p, &fx, &fy);
    const int eighths = FvmdVoteEighths(fx, fy);
    if (eighths == 0) continue;  // a zero-weight vote changes no bin
    counts[cell * kFvmdAngleBins + FvmdAngleBin(fx, fy)] += eighths;
  }
}

// Velocity votes (frames g >= 1) and, for kSecondDifference, second-difference votes
// (frames g >= 2) of sample k. Frame-global fields: a clip starting at c sees the global
// frame c + t as its local frame t, and only its first frames are zeroed.
void SampleFrameCounts(const TrackSetView& set, std::int64_t k, FvmdAccel accel,
                       const std::vector<int>& cell_of, FrameCounts* vel, FrameCounts* acc) {
  const std::int64_t T = set.num_frames, P = set.NumPoints();
  vel->assign(static_cast<std::size_t>(T * kFvmdBlockDim), 0);
  for (std::int64_t g = 1; g < T; ++g) {
    const float* x1 = set.Frame(k, g);
    const float* x0 = set.Frame(k, g - 1);
    VoteFrame(
        P, cell_of,
        [&](std::int64_t p, double* fx, double* fy) {
          *fx = static_cast<double>(x1[2 * p]) - static_cast<double>(x0[2 * p]);
          *fy = static_cast<double>(x1[2 * p + 1]) - static_cast<double>(x0[2 * p + 1]);
        },
        vel->data() + g * kFvmdBlockDim);
  }
  if (accel == FvmdAccel::kReference) return;  // acceleration votes equal velocity votes
  acc->assign(static_cast<std::size_t>(T * kFvmdBlockDim), 0);
  for (std::int64_t g = 2; g < T; ++g) {
    const float* x2 = set.Frame(k, g);
    const float* x1 = set.Frame(k, g - 1);
    const float* x0 = set.Frame(k, g - 2);
    VoteFrame(
        P, cell_of,
        [&](std::int64_t p, double* fx, double* fy) {
          for (int c = 0; c < 2; ++c) {
            const double v1 =
                static_cast<double>(x2[2 * p + c]) - static_cast<double>(x1[2 * p + c]);
            const double v0 =
                static_cast<double>(x1[2 * p + c]) - static_cast<double>(x0[2 * p + c]);
            (c == 0 ? *fx : *fy) = v1 - v0;
          }
        },
        acc->data() + g * kFvmdBlockDim);
  }
}

// Histogram of time block b of the clip starting at c, from frame counts, skipping the
// clip's first `zeroed` local frames (1 for velocity, 2 for acceleration); in eighths.
void BlockHistogram(const FrameCounts& counts, std::int64_t c, int b, int zeroed,
                    std::int32_t* out) {
  std::fill(out, out + kFvmdBlockDim, 0);
  for (int t = b * kFvmdCubeFrames; t < (b + 1) * kFvmdCubeFrames; ++t) {
    if (t < zeroed) continue;
    const std::int32_t* frame = counts.data() + (c + t) * kFvmdBlockDim;
    for (int i = 0; i < kFvmdBlockDim; ++i) out[i] += frame[i];
  }
}

void CheckFeatureInput(const TrackSetView& set, const char* what) {
  CheckTrackSet(set, what, 1, kFvmdClipFrames);
  if (set.grid_h < kFvmdCellsPerAxis || set.grid_w < kFvmdCellsPerAxis) {
    throw InputError(std::string(what) + ": FVMD needs a grid of at least 4 x 4 points, got " +
                     std::to_string(set.grid_h) + " x " + std::to_string(set.grid_w));
  }
}

// Shared driver: per sample, frame counts, then one row per clip written by `write_row`.
template <typename WriteRow>
FeatureMatrix BuildFeatures(const TrackSetView& set, FvmdAccel accel, int threads, int columns,
                            WriteRow write_row) {
  const std::int64_t clips = FvmdClipsPerSample(set.num_frames);
  const std::vector<int> cell_of = CellOfPoint(set.grid_h, set.grid_w);
  FeatureMatrix features(set.num_samples * clips, columns);
  ParallelFor(set.num_samples, threads, [&](std::int64_t k) {
    FrameCounts vel, acc;
    SampleFrameCounts(set, k, accel, cell_of, &vel, &acc);
    const FrameCounts& acc_source = accel == FvmdAccel::kReference ? vel : acc;
    std::int32_t hist[kFvmdBlockDim];
    for (std::int64_t c = 0; c < clips; ++c) {
      const Eigen::Index row = static_cast<Eigen::Index>(k * clips + c);
      write_row(vel, acc_source, c, hist, features.row(row));
    }
  });
  return features;
}

}  // namespace

const char* FvmdAccelName(FvmdAccel accel) {
  return accel == FvmdAccel::kReference ? "reference" : "second-difference";
}

bool ParseFvmdAccel(std::string_view name, FvmdAccel* accel) {
  if (name == "reference") {
    *accel = FvmdAccel::kReference;
    return true;
  }
  if (name == "second-difference") {
    *accel = FvmdAccel::kSecondDifference;
    return true;
  }
  return false;
}

std::int64_t FvmdClipsPerSample(std::int64_t num_frames) {
  return num_frames < kFvmdClipFrames ? 0 : num_frames - kFvmdClipFrames + 1;
}

int FvmdAngleBin(double fx, double fy) {
  // away from the bin edges (fx = 0, fy = 0, |fx| = |fy|) the octant decides the bin: the
  // exact formula below cannot disagree there, since its rounding errors are ~1e-16 rad
  const double ax = std::fabs(fx), ay = std::fabs(fy);
  const double big = std::max(ax, ay), small = std::min(ax, ay);
  if (small > kEdgeTolerance * big && big - small > kEdgeTolerance * big) {
    const bool steep = ax > ay;  // |angle from the +y axis| closer to pi/2 than to 0 or pi
    if (fy > 0.0) return fx > 0.0 ? (steep ? 5 : 4) : (steep ? 2 : 3);
    return fx > 0.0 ? (steep ? 6 : 7) : (steep ? 1 : 0);
  }
  // the formula itself: floored quotient via the exact remainder (a - fmod(a, w) is a
  // multiple of w), as NumPy's `//` computes it
  const double a = std::atan2(fx, fy) + kPi;
  const double q = std::round((a - std::fmod(a, kBinWidth)) / kBinWidth);
  return static_cast<int>(std::clamp(q, 0.0, static_cast<double>(kFvmdAngleBins - 1)));
}

int FvmdVoteEighths(double fx, double fy) {
  const double magnitude = std::sqrt(fx * fx + fy * fy);
  const double q = std::min(magnitude, 255.0) + 1.0;  // in [1, 256]
  // q = mantissa * 2^e with mantissa in [0.5, 1): log2(q) lies in [e - 1, e), so the ceiling
  // is e, or e - 1 for an exact power of two; only just above a power of two could log2's
  // rounding land on e - 1, and there the formula itself decides
  int e = 0;
  const double mantissa = std::frexp(q, &e);
  if (mantissa == 0.5) return e - 1;
  if (mantissa > 0.5 + kEdgeTolerance) return e;
  return static_cast<int>(std::ceil(std::clamp(std::log2(q), 0.0, 8.0)));
}

FeatureMatrix FvmdFeatures(const TrackSetView& set, FvmdAccel accel, int threads) {
  CheckFeatureInput(set, "metrics::FvmdFeatures()");
  return BuildFeatures(set, accel, threads, kFvmdFeatureDim,
                       [](const FrameCounts& vel, const FrameCounts& acc, std::int64_t c,
                          std::int32_t* hist, auto row) {
                         for (int b = 0; b < kFvmdTimeBlocks; ++b) {
                           BlockHistogram(vel, c, b, 1, hist);
                           for (int i = 0; i < kFvmdBlockDim; ++i)
                             row(b * kFvmdBlockDim + i) = hist[i] / 8.0;
                           BlockHistogram(acc, c, b, 2, hist);
                           for (int i = 0; i < kFvmdBlockDim; ++i) {
                             row(kFvmdFieldDim + b * kFvmdBlockDim + i) = hist[i] / 8.0;
                           }
                         }
                       });
}

FeatureMatrix FvmdCompactFeatures(const TrackSetView& set, FvmdAccel accel, int threads) {
  if (accel != FvmdAccel::kReference) return FvmdFeatures(set, accel, threads);
  CheckFeatureInput(set, "metrics::FvmdCompactFeatures()");
  const double sqrt2 = std::sqrt(2.0);
  return BuildFeatures(set, accel, threads, kFvmdFeatureDim - FvmdCompactNullDims(accel),
                       [sqrt2](const FrameCounts& vel, const FrameCounts& acc, std::int64_t c,
                               std::int32_t* hist, auto row) {
                         // velocity block 0, then blocks 1..3 (shared with the acceleration) scaled
                         // by sqrt 2
                         for (int b = 0; b < kFvmdTimeBlocks; ++b) {
                           BlockHistogram(vel, c, b, 1, hist);
                           const double scale = b == 0 ? 1.0 / 8.0 : sqrt2 / 8.0;
                           for (int i = 0; i < kFvmdBlockDim; ++i)
                             row(b * kFvmdBlockDim + i) = hist[i] * scale;
                         }
                         // acceleration block 0 (its first two frames are zeroed, unlike the
                         // velocity's one)
                         BlockHistogram(acc, c, 0, 2, hist);
                         for (int i = 0; i < kFvmdBlockDim; ++i)
                           row(kFvmdFieldDim + i) = hist[i] / 8.0;
                       });
}

int FvmdCompactNullDims(FvmdAccel accel) {
  return accel == FvmdAccel::kReference ? (kFvmdTimeBlocks - 1) * kFvmdBlockDim : 0;
}

}  // namespace ft::metrics
