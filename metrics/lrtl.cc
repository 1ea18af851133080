#include "metrics/lrtl.h"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "core/error.h"
#include "core/parallel_for.h"

namespace ft::metrics {

double LowRankResidual(const TrackSetView& set, std::int64_t k,
                       const std::vector<std::int64_t>& points) {
  const Eigen::Index n = static_cast<Eigen::Index>(points.size());
  const Eigen::Index cols = 2 * static_cast<Eigen::Index>(set.num_frames);
  // M: one row per point, [x_0..x_{T-1}, y_0..y_{T-1}]
  Eigen::MatrixXd m(n, cols);
  for (std::int64_t t = 0; t < set.num_frames; ++t) {
    const float* frame = set.Frame(k, t);
    for (Eigen::Index r = 0; r < n; ++r) {
      const std::int64_t p = points[static_cast<std::size_t>(r)];
      m(r, t) = static_cast<double>(frame[2 * p]);
      m(r, set.num_frames + t) = static_cast<double>(frame[2 * p + 1]);
    }
  }
  if (std::min(n, cols) <= kLrtlRank) return 0.0;  // rank <= 5: nothing beyond the fifth

  // the top-5 right singular vectors V5 are the top eigenvectors of the 2T x 2T Gram matrix;
  // M_5 = M V5 V5^T, and the residual is formed from M itself, so its accuracy is that of
  // M's entries (no squaring of small singular values)
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(cols, cols);
  gram.selfadjointView<Eigen::Lower>().rankUpdate(m.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram, Eigen::ComputeEigenvectors);
  const Eigen::MatrixXd v5 = eig.eigenvectors().rightCols(kLrtlRank);  // ascending order
  const Eigen::MatrixXd projected = (m * v5) * v5.transpose();
  return (m - projected).norm();
}

std::vector<LrtlValue> LrtlValues(const TrackSetView& pred, const std::int32_t* objects,
                                  int threads) {
  CheckTrackSet(pred, "metrics::LrtlValues(): pred");
  if (objects == nullptr) throw InputError("metrics::LrtlValues(): null objects");

  // objects with enough points, ascending id
  std::map<std::int32_t, std::vector<std::int64_t>> members;
  for (std::int64_t p = 0; p < pred.NumPoints(); ++p) {
    if (objects[p] < 0) {
      throw InputError("metrics::LrtlValues(): negative object id " + std::to_string(objects[p]) +
                       " at point " + std::to_string(p));
    }
    if (objects[p] >= 1) members[objects[p]].push_back(p);
  }
  std::vector<std::pair<std::int32_t, std::vector<std::int64_t>>> scored;
  for (auto& [id, points] : members) {
    if (static_cast<std::int64_t>(points.size()) >= kLrtlMinPoints) scored.emplace_back(id, points);
  }

  // one slot per (sample, object)
  const std::int64_t per_sample = static_cast<std::int64_t>(scored.size());
  std::vector<LrtlValue> values(static_cast<std::size_t>(pred.num_samples * per_sample));
  ParallelFor(pred.num_samples, threads, [&](std::int64_t k) {
    for (std::int64_t o = 0; o < per_sample; ++o) {
      LrtlValue& v = values[static_cast<std::size_t>(k * per_sample + o)];
      v.sample = k;
      v.object = scored[o].first;
      v.points = static_cast<std::int64_t>(scored[o].second.size());
      v.value = LowRankResidual(pred, k, scored[o].second);
    }
  });
  return values;
}

double Lrtl(const TrackSetView& pred, const std::int32_t* objects, int threads) {
  const std::vector<LrtlValue> values = LrtlValues(pred, objects, threads);
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (const LrtlValue& v : values) sum += v.value;
  return sum / static_cast<double>(values.size());
}

}  // namespace ft::metrics
