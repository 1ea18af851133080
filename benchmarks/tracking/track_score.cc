#include "benchmarks/tracking/track_score.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "core/version.h"
#include "metrics/point_tracks.h"

namespace ft::benchmarks {
namespace fs = std::filesystem;

namespace {

std::string Where(const fs::path& path, const char* flag) {
  return "'" + path.string() + "' (" + flag + ")";
}

// Reads `path` and checks it is `dtype` of rank `rank` with the given leading sizes (empty:
// any) and, for tracks, a last axis of 2 and finite values; visibilities hold 0 or 1.
NpyArray ReadChecked(const fs::path& path, const char* flag, bool tracks,
                     const std::vector<std::int64_t>& want) {
  const std::string where = Where(path, flag);
  NpyArray a = ReadNpy(path);
  const char* expected =
      tracks ? "a float32 array [V, T, Gy, Gx, 2]" : "a uint8 array [V, T, Gy, Gx]";
  const std::string got = std::string(DTypeName(a.dtype)) + " " + ShapeToString(a.shape);
  const bool rank_ok = tracks ? a.dtype == DType::kFloat32 && a.shape.size() == 5 && a.shape[4] == 2
                              : a.dtype == DType::kUInt8 && a.shape.size() == 4;
  if (!rank_ok) throw InputError(where + ": expected " + std::string(expected) + ", got " + got);
  if (!want.empty() && !std::equal(want.begin(), want.end(), a.shape.begin())) {
    throw InputError(where + ": expected " + std::string(expected) + " with [V, T, Gy, Gx] = " +
                     ShapeToString(want) + " (as --gt-tracks), got " + got);
  }
  if (a.shape[0] < 1 || a.shape[1] < 2 || a.shape[2] < 1 || a.shape[3] < 1) {
    throw InputError(where +
                     ": expected V >= 1 videos of T >= 2 frames and a grid of at least "
                     "1 x 1, got " +
                     got);
  }
  if (tracks) {
    const float* x = a.Data<float>();
    for (std::int64_t i = 0; i < a.NumElements(); ++i) {
      if (!std::isfinite(x[i])) {
        std::ostringstream v;
        v << x[i];
        throw InputError(where + ": non-finite value " + v.str() + " at flat index " +
                         std::to_string(i) + ", expected finite pixel coordinates");
      }
    }
  } else {
    const std::uint8_t* v = a.Data<std::uint8_t>();
    for (std::int64_t i = 0; i < a.NumElements(); ++i) {
      if (v[i] > 1) {
        throw InputError(where + ": value " + std::to_string(v[i]) + " at flat index " +
                         std::to_string(i) + ", expected 1 (visible) or 0 (occluded)");
      }
    }
  }
  return a;
}

// "W,H" -> (W, H), both 1..65536.
std::pair<int, int> ParseSize(const std::string& text) {
  const std::string msg =
      "--size: expected W,H (the frame size in pixels, e.g. 256,256), got '" + text + "'";
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos) throw InputError(msg);
  try {
    std::size_t used_w = 0, used_h = 0;
    const int w = std::stoi(text.substr(0, comma), &used_w);
    const int h = std::stoi(text.substr(comma + 1), &used_h);
    if (used_w != comma || used_h != text.size() - comma - 1 || w < 1 || h < 1 || w > 65536 ||
        h > 65536) {
      throw InputError(msg);
    }
    return {w, h};
  } catch (const std::logic_error&) {
    throw InputError(msg);
  }
}

}  // namespace

PointSubset ParsePointSubset(const std::string& name, const char* flag) {
  if (name == "all") return PointSubset::kAll;
  if (name == "moving") return PointSubset::kMoving;
  throw InputError(std::string(flag) + ": unknown subset '" + name +
                   "', expected one of: all, moving");
}

const char* PointSubsetName(PointSubset subset) {
  return subset == PointSubset::kAll ? "all" : "moving";
}

metrics::TapVidResult ScoreTracking(const float* gt_tracks, const std::uint8_t* gt_visible,
                                    const float* pred_tracks, const std::uint8_t* pred_visible,
                                    int videos, int frames, int points, PointSubset subset,
                                    double scale_x, double scale_y) {
  const std::int64_t floats = std::int64_t{frames} * points * 2;
  const std::int64_t flags = std::int64_t{frames} * points;
  std::vector<std::vector<std::uint8_t>> moving(static_cast<std::size_t>(videos));
  std::vector<metrics::PointTrackPair> pairs;
  for (int v = 0; v < videos; ++v) {
    metrics::PointTrackPair pair;
    pair.gt = {gt_tracks + v * floats, gt_visible + v * flags, frames, points};
    pair.pred = {pred_tracks + v * floats, pred_visible + v * flags, frames, points};
    pair.scale_x = scale_x;
    pair.scale_y = scale_y;
    if (subset == PointSubset::kMoving) {
      moving[static_cast<std::size_t>(v)] = metrics::MovingPoints(pair.gt, scale_x, scale_y);
      pair.subset = moving[static_cast<std::size_t>(v)].data();
    }
    pairs.push_back(pair);
  }
  try {
    return metrics::ComputeTapVid(pairs);
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + " (subset '" + PointSubsetName(subset) + "')");
  }
}

OrderedJson TapVidJson(const metrics::TapVidMetrics& m) {
  OrderedJson j = OrderedJson::object();
  for (const auto& [key, value] : m.Named()) {
    j[key] = std::isfinite(value) ? OrderedJson(value) : OrderedJson();
  }
  return j;
}

metrics::TapVidMetrics RunTrackScore(const TrackScoreConfig& config) {
  if (config.json.empty()) throw InputError("--json: an output path is required");
  const PointSubset subset = ParsePointSubset(config.subset, "--subset");
  const auto [width, height] = config.size.empty() ? std::pair<int, int>{metrics::kTapVidFrameSize,
                                                                         metrics::kTapVidFrameSize}
                                                   : ParseSize(config.size);

  // the four arrays, each checked against --gt-tracks' sizes
  const NpyArray gt = ReadChecked(config.gt_tracks, "--gt-tracks", true, {});
  const std::vector<std::int64_t> sizes(gt.shape.begin(), gt.shape.begin() + 4);
  const NpyArray gt_visible = ReadChecked(config.gt_visible, "--gt-visible", false, sizes);
  const NpyArray pred = ReadChecked(config.pred_tracks, "--pred-tracks", true, sizes);
  const NpyArray pred_visible = ReadChecked(config.pred_visible, "--pred-visible", false, sizes);

  const int videos = static_cast<int>(sizes[0]), frames = static_cast<int>(sizes[1]);
  const int points = static_cast<int>(sizes[2] * sizes[3]);
  const auto [scale_x, scale_y] = metrics::TapVidScale(width, height);
  const metrics::TapVidResult r = ScoreTracking(
      gt.Data<float>(), gt_visible.Data<std::uint8_t>(), pred.Data<float>(),
      pred_visible.Data<std::uint8_t>(), videos, frames, points, subset, scale_x, scale_y);

  // the report: TAP-Vid's keys first, then each scored video, then the provenance
  OrderedJson report = TapVidJson(r.mean);
  OrderedJson per_video = OrderedJson::array();
  for (std::size_t i = 0; i < r.per_video.size(); ++i) {
    OrderedJson v = {{"video", r.scored[i]}};
    v.update(TapVidJson(r.per_video[i]));
    per_video.push_back(v);
  }
  report["per_video"] = per_video;
  report["config"] = {{"gt_tracks", config.gt_tracks.string()},
                      {"gt_visible", config.gt_visible.string()},
                      {"pred_tracks", config.pred_tracks.string()},
                      {"pred_visible", config.pred_visible.string()},
                      {"size", {width, height}},
                      {"scale", {scale_x, scale_y}},
                      {"subset", PointSubsetName(subset)},
                      {"query_mode", "first"},
                      {"query_frame", 0},
                      {"videos", videos},
                      {"videos_scored", static_cast<int>(r.per_video.size())},
                      {"frames", frames},
                      {"grid", {sizes[2], sizes[3]}},
                      {"version", kVersion},
                      {"git_commit", kGitCommit}};
  WriteJsonFile(config.json, report);
  return r.mean;
}

}  // namespace ft::benchmarks
