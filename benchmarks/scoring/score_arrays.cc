#include "benchmarks/scoring/score_arrays.h"

#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/version.h"
#include "metrics/metric_columns.h"

namespace ft::benchmarks {
namespace {

// Object ids as int32, from any of the accepted integer dtypes.
template <typename T>
std::vector<std::int32_t> ToObjectIds(const ArrayView& array, const std::string& where) {
  const T* data = static_cast<const T*>(array.data);
  std::vector<std::int32_t> ids(static_cast<std::size_t>(array.NumElements()));
  for (std::int64_t i = 0; i < array.NumElements(); ++i) {
    const std::int64_t v = static_cast<std::int64_t>(data[i]);
    if (v < 0 || v > std::numeric_limits<std::int32_t>::max()) {
      throw InputError(where + ": object id " + std::to_string(v) + " at " +
                       FlatIndexToString(i, array.shape) +
                       " is out of range (expected 0 = floor or a positive id)");
    }
    ids[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(v);
  }
  return ids;
}

}  // namespace

std::int64_t ArrayView::NumElements() const {
  std::int64_t n = 1;
  for (std::int64_t d : shape) n *= d;
  return n;
}

ArrayView ViewOf(const NpyArray& array) { return {array.dtype, array.shape, array.bytes.data()}; }

std::string ScoreInputName(const std::filesystem::path& path, const char* flag) {
  return "'" + path.string() + "' (" + flag + ")";
}

std::vector<metrics::SceneTracks> ScoreInputs::Scenes() const {
  const auto view = [](const ArrayView& a, std::int64_t s) {
    metrics::TrackSetView v;
    v.num_samples = a.shape[1];
    v.num_frames = a.shape[2];
    v.grid_h = a.shape[3];
    v.grid_w = a.shape[4];
    v.data = static_cast<const float*>(a.data) + s * v.NumFloats();
    return v;
  };
  std::vector<metrics::SceneTracks> scenes;
  for (std::int64_t s = 0; s < NumScenes(); ++s) {
    metrics::SceneTracks scene;
    scene.pred = view(pred_view, s);
    scene.gt = view(gt_view, s);
    if (!objects.empty()) scene.objects = objects.data() + s * scene.gt.NumPoints();
    scenes.push_back(scene);
  }
  return scenes;
}

void ValidateTrackArray(const NpyArray& array, const std::filesystem::path& path,
                        const char* flag) {
  ValidateTrackArray(ViewOf(array), ScoreInputName(path, flag));
}

void ValidateTrackArray(const ArrayView& array, const std::string& where) {
  const std::string got = std::string(DTypeName(array.dtype)) + " " + ShapeToString(array.shape);
  // dtype and rank
  if (array.dtype != DType::kFloat32 || array.shape.size() != 6 || array.shape[5] != 2) {
    throw InputError(where + ": expected a float32 array [S, K, T, Gy, Gx, 2], got " + got);
  }
  // sizes
  const std::int64_t S = array.shape[0], K = array.shape[1], T = array.shape[2];
  const std::int64_t Gy = array.shape[3], Gx = array.shape[4];
  if (S < 1 || K < 1) {
    throw InputError(where + ": expected at least one scene and one sample, got " + got);
  }
  if (T < metrics::kFvmdClipFrames) {
    throw InputError(where + ": T = " + std::to_string(T) +
                     " frames, expected T >= 16 (one FVMD clip is 16 frames), got " + got);
  }
  if (Gy < metrics::kFvmdCellsPerAxis || Gx < metrics::kFvmdCellsPerAxis) {
    throw InputError(where + ": a " + std::to_string(Gy) + " x " + std::to_string(Gx) +
                     " grid, expected Gy, Gx >= 4 (FVMD uses 4 x 4 cells), got " + got);
  }
  if (K * metrics::FvmdClipsPerSample(T) < 2) {
    throw InputError(where + ": K = " + std::to_string(K) + " and T = " + std::to_string(T) +
                     " give one FVMD clip per scene, expected K >= 2 or T >= 17 (a covariance "
                     "needs 2 samples)");
  }
  // values
  const float* data = static_cast<const float*>(array.data);
  for (std::int64_t i = 0; i < array.NumElements(); ++i) {
    if (!std::isfinite(data[i])) {
      std::ostringstream value;
      value << data[i];
      throw InputError(where + ": non-finite value " + value.str() + " at " +
                       FlatIndexToString(i, array.shape) + ", expected finite pixel coordinates");
    }
  }
}

ClipSpec ParseClipFrame(const std::string& text) {
  ClipSpec spec;
  const std::size_t sep = text.find_first_of(",x");
  char* end = nullptr;
  const long w = sep == std::string::npos ? 0 : std::strtol(text.c_str(), &end, 10);
  const bool w_ok = sep != std::string::npos && end == text.c_str() + sep;
  const long h = w_ok ? std::strtol(text.c_str() + sep + 1, &end, 10) : 0;
  if (!w_ok || *end != '\0' || sep + 1 == text.size() || w < 1 || h < 1 || w > 1 << 20 ||
      h > 1 << 20) {
    throw InputError("--clip-frame: expected the frame size W,H in pixels (e.g. 256,256), got '" +
                     text + "'");
  }
  spec.width = static_cast<int>(w);
  spec.height = static_cast<int>(h);
  return spec;
}

std::optional<double> ParseClipMargin(const std::string& text) {
  if (text == "none") return std::nullopt;
  char* end = nullptr;
  const double m = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(m) || m < 0) {
    throw InputError(
        "--clip-margin: expected a margin >= 0 in frame sizes (1: clamp to "
        "[-W, 2W] x [-H, 2H]) or none, got '" +
        text + "'");
  }
  return m;
}

std::optional<ClipSpec> ClipFromFlags(const std::string& clip_frame,
                                      const std::string& clip_margin) {
  if (clip_frame.empty()) {
    if (!clip_margin.empty())
      throw InputError("--clip-margin needs --clip-frame W,H (the arrays' frame size)");
    return std::nullopt;
  }
  ClipSpec clip = ParseClipFrame(clip_frame);
  if (!clip_margin.empty()) {
    const std::optional<double> m = ParseClipMargin(clip_margin);
    if (!m) throw InputError("--clip-margin none: leave out --clip-frame instead");
    clip.margin = *m;
  }
  return clip;
}

std::optional<metrics::ClipWindow> ScoreClipWindow(const std::optional<ClipSpec>& clip) {
  if (!clip) return std::nullopt;
  if (clip->width < 1 || clip->height < 1 || !std::isfinite(clip->margin) || clip->margin < 0) {
    throw InputError(
        "--clip-frame, --clip-margin: expected a positive frame size and a margin "
        ">= 0");
  }
  return metrics::ClipWindow::Frame(clip->width, clip->height, clip->margin);
}

metrics::FvmdAccel CheckScoreOptions(const std::string& fvmd_accel, int threads) {
  metrics::FvmdAccel accel = metrics::FvmdAccel::kReference;
  if (!metrics::ParseFvmdAccel(fvmd_accel, &accel)) {
    throw InputError("--fvmd-accel: unknown variant '" + fvmd_accel +
                     "', expected one of: reference, second-difference");
  }
  if (threads < 0) {
    throw InputError("--threads: expected 0 (all cores) or a positive count, got " +
                     std::to_string(threads));
  }
  return accel;
}

void CheckSameTrackGrid(const ArrayView& pred, const std::string& pred_name, const ArrayView& gt,
                        const std::string& gt_name) {
  const auto& g = gt.shape;
  const auto& p = pred.shape;
  if (p[0] != g[0] || p[2] != g[2] || p[3] != g[3] || p[4] != g[4]) {
    throw InputError(pred_name + ": shape " + ShapeToString(p) + " does not match " + gt_name +
                     " shape " + ShapeToString(g) +
                     ", expected the same S, T, Gy, Gx (K may differ)");
  }
}

std::vector<std::int32_t> CheckedObjectIds(const ArrayView& obj, const std::string& where,
                                           const ArrayView& gt) {
  const auto& g = gt.shape;
  const std::vector<std::int64_t> expected = {g[0], g[3], g[4]};
  const std::string want = "an integer array (uint8, int32 or int64) of shape " +
                           ShapeToString(expected) + " = [S, Gy, Gx]";
  if (obj.shape != expected) {
    throw InputError(where + ": expected " + want + ", got " + DTypeName(obj.dtype) + " " +
                     ShapeToString(obj.shape));
  }
  switch (obj.dtype) {
    case DType::kUInt8:
      return ToObjectIds<std::uint8_t>(obj, where);
    case DType::kInt32:
      return ToObjectIds<std::int32_t>(obj, where);
    case DType::kInt64:
      return ToObjectIds<std::int64_t>(obj, where);
    default:
      throw InputError(where + ": expected " + want + ", got " + DTypeName(obj.dtype) + " " +
                       ShapeToString(obj.shape));
  }
}

ScoreInputs LoadScoreInputs(const ScoreConfig& config) {
  ScoreInputs in;
  in.accel = CheckScoreOptions(config.fvmd_accel, config.threads);
  in.clip = ScoreClipWindow(config.clip);

  // track arrays, each on its own, then against each other
  const std::string gt_name = ScoreInputName(config.gt, "--gt");
  const std::string pred_name = ScoreInputName(config.pred, "--pred");
  in.gt = ReadNpy(config.gt);
  in.gt_view = ViewOf(in.gt);
  ValidateTrackArray(in.gt_view, gt_name);
  in.pred = ReadNpy(config.pred);
  in.pred_view = ViewOf(in.pred);
  ValidateTrackArray(in.pred_view, pred_name);
  CheckSameTrackGrid(in.pred_view, pred_name, in.gt_view, gt_name);

  // object ids, integer [S, Gy, Gx]
  if (!config.objects.empty()) {
    const NpyArray obj = ReadNpy(config.objects);
    in.objects =
        CheckedObjectIds(ViewOf(obj), ScoreInputName(config.objects, "--objects"), in.gt_view);
  }
  return in;
}

metrics::MetricSuiteResult Score(const ScoreInputs& inputs, int threads) {
  metrics::MetricSuiteOptions options;
  options.accel = inputs.accel;
  options.threads = threads;
  options.clip = inputs.clip;
  return metrics::ComputeMetricSuite(inputs.Scenes(), options);
}

metrics::MetricSuiteResult ScoreArrays(const ScoreConfig& config) {
  return Score(LoadScoreInputs(config), config.threads);
}

OrderedJson ScoreReport(const metrics::MetricSuiteResult& result, const ScoreInputs& inputs,
                        const ScoreConfig& config) {
  // the metric columns in their order; one not computed (lrtl without objects) is left out,
  // and nlohmann writes a NaN as null
  OrderedJson report;
  for (const metrics::MetricColumn& c : metrics::MetricColumns()) {
    if (c.computed == nullptr || c.computed(result)) report[c.key] = c.get(result);
  }

  // provenance: what was scored and by which build
  OrderedJson cfg;
  cfg["gt"] = config.gt.string();
  cfg["pred"] = config.pred.string();
  cfg["objects"] = config.objects.empty() ? OrderedJson() : OrderedJson(config.objects.string());
  cfg["fvmd_accel"] = metrics::FvmdAccelName(inputs.accel);
  cfg["threads"] = config.threads;
  cfg["clip"] = config.clip ? OrderedJson({{"frame", {config.clip->width, config.clip->height}},
                                           {"margin", config.clip->margin}})
                            : OrderedJson();
  cfg["scenes"] = inputs.gt_view.shape[0];
  cfg["gt_samples"] = inputs.gt_view.shape[1];
  cfg["pred_samples"] = inputs.pred_view.shape[1];
  cfg["frames"] = inputs.gt_view.shape[2];
  cfg["grid"] = {inputs.gt_view.shape[3], inputs.gt_view.shape[4]};
  for (const metrics::MetricColumn& c : metrics::MetricColumns()) {
    if (c.count != nullptr && (c.computed == nullptr || c.computed(result))) {
      cfg[std::string(c.key) + "_count"] = c.count(result);
    }
  }
  cfg["version"] = kVersion;
  cfg["git_commit"] = kGitCommit;
  cfg["eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                 "." + std::to_string(EIGEN_MINOR_VERSION);
  report["config"] = cfg;
  return report;
}

metrics::MetricSuiteResult RunScore(const ScoreConfig& config) {
  if (config.json.empty()) throw InputError("--json: an output path is required");
  const ScoreInputs inputs = LoadScoreInputs(config);
  const metrics::MetricSuiteResult result = Score(inputs, config.threads);
  WriteJsonFile(config.json, ScoreReport(result, inputs, config));
  return result;
}

}  // namespace ft::benchmarks
