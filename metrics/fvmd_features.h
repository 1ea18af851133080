#pragma once
// FVMD motion features of track grids (Liu et al. 2024, "Fréchet Video Motion Distance"),
// following the public reference code (fvmd/extract_motion_features.py) on exact tracks.
//
// Per sample, every 16-frame window (stride 1) is one clip. Within a clip, the velocity
// v[t] = X[t] - X[t-1] (t >= 1, v[0] = 0) and an acceleration field (see FvmdAccel) are
// binned into 4 x 4 x 4 space-time cubes (4 blocks of 4 frames; 4 x 4 cells of
// (Gy/4) x (Gx/4) grid points, remainder cropped), each an 8-bin angle histogram of
// magnitude-weighted votes. One clip gives 2 x 64 x 8 = 1024 values: the velocity
// histograms then the acceleration histograms, each in (time block, cell row, cell column,
// bin) order. Values are sums of vote weights, multiples of 1/8 (dimensionless).
#include <cstdint>
#include <string_view>

#include "metrics/frechet_distance.h"
#include "metrics/track_set.h"

namespace ft::metrics {

// Which acceleration field enters the features.
enum class FvmdAccel {
  // What the public reference code computes: its calc_acceleration() is applied to the
  // positions, so a[t] = X[t] - X[t-1] for t >= 2, a[0] = a[1] = 0 (the default).
  kReference,
  // The paper's intent, a true second difference: a[t] = v[t] - v[t-1] for t >= 2,
  // a[0] = a[1] = 0.
  kSecondDifference,
};

// "reference" or "second-difference".
const char* FvmdAccelName(FvmdAccel accel);
// Inverse of FvmdAccelName(); returns false (and leaves *accel alone) for any other name.
bool ParseFvmdAccel(std::string_view name, FvmdAccel* accel);

inline constexpr int kFvmdClipFrames = 16;                                 // frames per clip
inline constexpr int kFvmdCubeFrames = 4;                                  // frames per time block
inline constexpr int kFvmdTimeBlocks = kFvmdClipFrames / kFvmdCubeFrames;  // 4
inline constexpr int kFvmdCellsPerAxis = 4;  // cells along Gy and along Gx
inline constexpr int kFvmdAngleBins = 8;
inline constexpr int kFvmdBlockDim = kFvmdCellsPerAxis * kFvmdCellsPerAxis * kFvmdAngleBins;  // 128
inline constexpr int kFvmdFieldDim = kFvmdTimeBlocks * kFvmdBlockDim;  // 512 per field
inline constexpr int kFvmdFeatureDim = 2 * kFvmdFieldDim;              // 1024 per clip

// Clips per sample for T frames: T - 15 (stride 1), or 0 when T < 16.
std::int64_t FvmdClipsPerSample(std::int64_t num_frames);

// Angle bin of a motion vector f = (fx, fy) in pixels per frame:
// clamp(floor((atan2(fx, fy) + pi) / (2 pi / 8)), 0, 7). Note the argument order (x first),
// as in the reference. The floor is the exact floored quotient of the two doubles (NumPy's
// `//`), so vectors on a bin edge fall where the reference puts them.
int FvmdAngleBin(double fx, double fy);

// Vote weight of f in eighths: ceil(clamp(log2(min(|f|, 255) + 1), 0, 8)), an integer in
// 0..8 (the weight itself is this / 8). A zero vector votes 0; |f| > 1 px votes at least 2/8.
int FvmdVoteEighths(double fx, double fy);

// FVMD features of every clip of every sample of `set` (which needs T >= 16, Gy >= 4,
// Gx >= 4): a (K * (T - 15)) x 1024 matrix, row k * (T - 15) + c for clip c (frames
// c..c+15) of sample k, columns as in the file comment. Samples are processed on up to
// `threads` threads (<= 0: all cores); the result does not depend on the thread count.
FeatureMatrix FvmdFeatures(const TrackSetView& set, FvmdAccel accel, int threads = 1);

// The same features in compact coordinates for the Fréchet distance. With the `reference`
// acceleration, blocks 1..3 of the acceleration histograms equal blocks 1..3 of the velocity
// histograms in every clip (for t >= 2 both are X[t] - X[t-1]), so every feature vector lies
// in a 640-dimensional subspace. This returns the coordinates of the features in an
// orthonormal basis of it: [velocity block 0, sqrt(2) x velocity blocks 1..3, acceleration
// block 0] (640 columns). Distances, means' differences, traces and covariance spectra are
// unchanged; the 1024 - 640 = FvmdCompactNullDims() directions left out carry zero variance
// in every set. With `second-difference` this is FvmdFeatures() (1024 columns, 0 null dims).
FeatureMatrix FvmdCompactFeatures(const TrackSetView& set, FvmdAccel accel, int threads = 1);

// Feature dimensions FvmdCompactFeatures() leaves out (384 for kReference, 0 otherwise).
int FvmdCompactNullDims(FvmdAccel accel);

}  // namespace ft::metrics
