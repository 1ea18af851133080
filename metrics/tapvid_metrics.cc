#include "metrics/tapvid_metrics.h"

#include "core/error.h"
#include "metrics/jaccard.h"
#include "metrics/occlusion_accuracy.h"
#include "metrics/points_within.h"

namespace ft::metrics {

namespace {

// "1" for 1.0: the thresholds are whole pixels.
std::string ThresholdName(double d) { return std::to_string(static_cast<int>(d)); }

double Mean(const std::array<double, 5>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

}  // namespace

std::vector<std::pair<std::string, double>> TapVidMetrics::Named() const {
  std::vector<std::pair<std::string, double>> out;
  out.emplace_back("occlusion_accuracy", occlusion_accuracy);
  for (std::size_t i = 0; i < kTapVidThresholds.size(); ++i) {
    out.emplace_back("pts_within_" + ThresholdName(kTapVidThresholds[i]), pts_within[i]);
  }
  for (std::size_t i = 0; i < kTapVidThresholds.size(); ++i) {
    out.emplace_back("jaccard_" + ThresholdName(kTapVidThresholds[i]), jaccard[i]);
  }
  out.emplace_back("average_jaccard", average_jaccard);
  out.emplace_back("average_pts_within_thresh", average_pts_within_thresh);
  return out;
}

TapVidMetrics ComputeTapVidVideo(const PointTrackPair& pair) {
  TapVidMetrics m;
  m.occlusion_accuracy = OcclusionAccuracy(pair);
  for (std::size_t i = 0; i < kTapVidThresholds.size(); ++i) {
    m.pts_within[i] = PointsWithin(pair, kTapVidThresholds[i]);
    m.jaccard[i] = Jaccard(pair, kTapVidThresholds[i]);
  }
  m.average_jaccard = Mean(m.jaccard);
  m.average_pts_within_thresh = Mean(m.pts_within);
  return m;
}

TapVidMetrics MeanTapVid(const std::vector<TapVidMetrics>& per_video) {
  if (per_video.empty()) throw InputError("point tracks: no video to average");
  const double n = static_cast<double>(per_video.size());
  TapVidMetrics mean;
  for (const TapVidMetrics& m : per_video) {
    mean.occlusion_accuracy += m.occlusion_accuracy;
    for (std::size_t i = 0; i < kTapVidThresholds.size(); ++i) {
      mean.pts_within[i] += m.pts_within[i];
      mean.jaccard[i] += m.jaccard[i];
    }
    mean.average_jaccard += m.average_jaccard;
    mean.average_pts_within_thresh += m.average_pts_within_thresh;
  }
  mean.occlusion_accuracy /= n;
  for (std::size_t i = 0; i < kTapVidThresholds.size(); ++i) {
    mean.pts_within[i] /= n;
    mean.jaccard[i] /= n;
  }
  mean.average_jaccard /= n;
  mean.average_pts_within_thresh /= n;
  return mean;
}

TapVidResult ComputeTapVid(const std::vector<PointTrackPair>& videos) {
  TapVidResult r;
  for (std::size_t v = 0; v < videos.size(); ++v) {
    if (EvaluatedEntries(videos[v]) == 0) continue;  // nothing of this video in the subset
    r.per_video.push_back(ComputeTapVidVideo(videos[v]));
    r.scored.push_back(static_cast<int>(v));
  }
  if (r.per_video.empty()) {
    throw InputError("point tracks: no video has a point in the evaluated subset");
  }

  r.mean = MeanTapVid(r.per_video);
  return r;
}

}  // namespace ft::metrics
