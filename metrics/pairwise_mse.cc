#include "metrics/pairwise_mse.h"

#include <algorithm>

#include "core/error.h"
#include "core/parallel_for.h"

namespace ft::metrics {
namespace {

constexpr int kLanes = 8;              // independent partial sums (vectorisable)
constexpr std::int64_t kChunk = 2048;  // floats per cache chunk
constexpr std::int64_t kRowBlock = 4;  // predicted samples sharing one pass over gt

// Sum of squared differences of n floats, in a fixed lane order (same result for any caller).
double SquaredDistance(const float* a, const float* b, std::int64_t n) {
  double lanes[kLanes] = {};
  std::int64_t i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    for (int q = 0; q < kLanes; ++q) {
      const double d = static_cast<double>(a[i + q]) - static_cast<double>(b[i + q]);
      lanes[q] += d * d;
    }
  }
  for (int q = 0; i < n; ++i, ++q) {
    const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
    lanes[q] += d * d;
  }
  double sum = 0.0;
  for (int q = 0; q < kLanes; ++q) sum += lanes[q];
  return sum;
}

}  // namespace

double Mse(const float* a, const float* b, std::int64_t num_frames, std::int64_t num_points) {
  if (num_frames < 2 || num_points < 1) {
    throw InputError("metrics::Mse(): needs T >= 2 and at least one point");
  }
  // future frames only: skip frame 0, then chunk by chunk as ComputePairwiseMse() does
  const std::int64_t offset = num_points * 2;
  const std::int64_t length = (num_frames - 1) * num_points * 2;
  double sum = 0.0;
  for (std::int64_t c = 0; c < length; c += kChunk) {
    const std::int64_t n = std::min(kChunk, length - c);
    sum += SquaredDistance(a + offset + c, b + offset + c, n);
  }
  return sum / static_cast<double>((num_frames - 1) * num_points);
}

PairwiseMse ComputePairwiseMse(const TrackSetView& pred, const TrackSetView& gt, int threads) {
  CheckTrackSet(pred, "metrics::ComputePairwiseMse(): pred", 1, 2);
  CheckTrackSet(gt, "metrics::ComputePairwiseMse(): gt", 1, 2);
  CheckSameGrid(pred, gt, "metrics::ComputePairwiseMse()");
  PairwiseMse out;
  out.num_pred = pred.num_samples;
  out.num_gt = gt.num_samples;
  out.values.assign(static_cast<std::size_t>(out.num_pred * out.num_gt), 0.0);

  const std::int64_t offset = pred.FrameStride();
  const std::int64_t length = (pred.num_frames - 1) * pred.FrameStride();
  const double denominator = static_cast<double>((pred.num_frames - 1) * pred.NumPoints());
  const std::int64_t blocks = (out.num_pred + kRowBlock - 1) / kRowBlock;

  // a block of predicted rows sweeps all gt samples chunk by chunk, so each gt chunk is
  // read once per block from cache; per entry the summation order is chunk, then lane
  ParallelFor(blocks, threads, [&](std::int64_t block) {
    const std::int64_t i0 = block * kRowBlock;
    const std::int64_t i1 = std::min(out.num_pred, i0 + kRowBlock);
    double* rows = out.values.data() + i0 * out.num_gt;
    for (std::int64_t c = 0; c < length; c += kChunk) {
      const std::int64_t n = std::min(kChunk, length - c);
      for (std::int64_t j = 0; j < out.num_gt; ++j) {
        const float* g = gt.Sample(j) + offset + c;
        for (std::int64_t i = i0; i < i1; ++i) {
          rows[(i - i0) * out.num_gt + j] += SquaredDistance(pred.Sample(i) + offset + c, g, n);
        }
      }
    }
    for (std::int64_t e = 0; e < (i1 - i0) * out.num_gt; ++e) rows[e] /= denominator;
  });
  return out;
}

PairwiseMse ComputeSelfPairwiseMse(const TrackSetView& set, int threads) {
  CheckTrackSet(set, "metrics::ComputeSelfPairwiseMse()", 1, 2);
  PairwiseMse out;
  out.num_pred = out.num_gt = set.num_samples;
  const std::int64_t k = set.num_samples;
  out.values.assign(static_cast<std::size_t>(k * k), 0.0);

  const std::int64_t offset = set.FrameStride();
  const std::int64_t length = (set.num_frames - 1) * set.FrameStride();
  const double denominator = static_cast<double>((set.num_frames - 1) * set.NumPoints());
  const std::int64_t blocks = (k + kRowBlock - 1) / kRowBlock;

  // the upper triangle as ComputePairwiseMse() sums it (chunk, then lane); a difference squared
  // is the same either way round, so the mirrored entry is the same bits
  ParallelFor(blocks, threads, [&](std::int64_t block) {
    const std::int64_t i0 = block * kRowBlock;
    const std::int64_t i1 = std::min(k, i0 + kRowBlock);
    double* rows = out.values.data() + i0 * k;
    for (std::int64_t c = 0; c < length; c += kChunk) {
      const std::int64_t n = std::min(kChunk, length - c);
      for (std::int64_t j = i0 + 1; j < k; ++j) {
        const float* b = set.Sample(j) + offset + c;
        for (std::int64_t i = i0; i < std::min(i1, j); ++i) {
          rows[(i - i0) * k + j] += SquaredDistance(set.Sample(i) + offset + c, b, n);
        }
      }
    }
    for (std::int64_t i = i0; i < i1; ++i) {
      for (std::int64_t j = i + 1; j < k; ++j) rows[(i - i0) * k + j] /= denominator;
    }
  });
  for (std::int64_t i = 0; i < k; ++i) {
    for (std::int64_t j = i + 1; j < k; ++j) out.values[j * k + i] = out.values[i * k + j];
  }
  return out;
}

}  // namespace ft::metrics
