#include "benchmarks/score_arrays.h"

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/version.h"

namespace ft::benchmarks {
namespace {

// "'path' (--flag)": how every message names its file.
std::string Where(const std::filesystem::path& path, const char* flag) {
  return "'" + path.string() + "' (" + flag + ")";
}

std::string IndexToString(std::int64_t flat, const std::vector<std::int64_t>& shape) {
  std::vector<std::int64_t> index(shape.size());
  for (std::size_t d = shape.size(); d-- > 0;) {
    index[d] = flat % shape[d];
    flat /= shape[d];
  }
  return ShapeToString(index);
}

// Object ids as int32, from any of the accepted integer dtypes.
template <typename T>
std::vector<std::int32_t> ToObjectIds(const NpyArray& array, const std::string& where) {
  const T* data = array.Data<T>();
  std::vector<std::int32_t> ids(static_cast<std::size_t>(array.NumElements()));
  for (std::int64_t i = 0; i < array.NumElements(); ++i) {
    const std::int64_t v = static_cast<std::int64_t>(data[i]);
    if (v < 0 || v > std::numeric_limits<std::int32_t>::max()) {
      throw InputError(where + ": object id " + std::to_string(v) + " at " +
                       IndexToString(i, array.shape) +
                       " is out of range (expected 0 = floor or a positive id)");
    }
    ids[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(v);
  }
  return ids;
}

}  // namespace

std::vector<metrics::SceneTracks> ScoreInputs::Scenes() const {
  const auto view = [](const NpyArray& a, std::int64_t s) {
    metrics::TrackSetView v;
    v.num_samples = a.shape[1];
    v.num_frames = a.shape[2];
    v.grid_h = a.shape[3];
    v.grid_w = a.shape[4];
    v.data = a.Data<float>() + s * v.NumFloats();
    return v;
  };
  std::vector<metrics::SceneTracks> scenes;
  for (std::int64_t s = 0; s < NumScenes(); ++s) {
    metrics::SceneTracks scene;
    scene.pred = view(pred, s);
    scene.gt = view(gt, s);
    if (!objects.empty()) scene.objects = objects.data() + s * scene.gt.NumPoints();
    scenes.push_back(scene);
  }
  return scenes;
}

void ValidateTrackArray(const NpyArray& array, const std::filesystem::path& path,
                        const char* flag) {
  const std::string where = Where(path, flag);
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
  const float* data = array.Data<float>();
  for (std::int64_t i = 0; i < array.NumElements(); ++i) {
    if (!std::isfinite(data[i])) {
      std::ostringstream value;
      value << data[i];
      throw InputError(where + ": non-finite value " + value.str() + " at " +
                       IndexToString(i, array.shape) + ", expected finite pixel coordinates");
    }
  }
}

ScoreInputs LoadScoreInputs(const ScoreConfig& config) {
  ScoreInputs in;
  if (!metrics::ParseFvmdAccel(config.fvmd_accel, &in.accel)) {
    throw InputError("--fvmd-accel: unknown variant '" + config.fvmd_accel +
                     "', expected one of: reference, second-difference");
  }
  if (config.threads < 0) {
    throw InputError("--threads: expected 0 (all cores) or a positive count, got " +
                     std::to_string(config.threads));
  }

  // track arrays, each on its own, then against each other
  in.gt = ReadNpy(config.gt);
  ValidateTrackArray(in.gt, config.gt, "--gt");
  in.pred = ReadNpy(config.pred);
  ValidateTrackArray(in.pred, config.pred, "--pred");
  const auto& g = in.gt.shape;
  const auto& p = in.pred.shape;
  if (p[0] != g[0] || p[2] != g[2] || p[3] != g[3] || p[4] != g[4]) {
    throw InputError(Where(config.pred, "--pred") + ": shape " + ShapeToString(p) +
                     " does not match " + Where(config.gt, "--gt") + " shape " + ShapeToString(g) +
                     ", expected the same S, T, Gy, Gx (K may differ)");
  }

  // object ids, integer [S, Gy, Gx]
  if (!config.objects.empty()) {
    const NpyArray obj = ReadNpy(config.objects);
    const std::string where = Where(config.objects, "--objects");
    const std::vector<std::int64_t> expected = {g[0], g[3], g[4]};
    const std::string want = "an integer array (uint8, int32 or int64) of shape " +
                             ShapeToString(expected) + " = [S, Gy, Gx]";
    if (obj.shape != expected) {
      throw InputError(where + ": expected " + want + ", got " + DTypeName(obj.dtype) + " " +
                       ShapeToString(obj.shape));
    }
    switch (obj.dtype) {
      case DType::kUInt8:
        in.objects = ToObjectIds<std::uint8_t>(obj, where);
        break;
      case DType::kInt32:
        in.objects = ToObjectIds<std::int32_t>(obj, where);
        break;
      case DType::kInt64:
        in.objects = ToObjectIds<std::int64_t>(obj, where);
        break;
      default:
        throw InputError(where + ": expected " + want + ", got " + DTypeName(obj.dtype) + " " +
                         ShapeToString(obj.shape));
    }
  }
  return in;
}

metrics::MetricSuiteResult Score(const ScoreInputs& inputs, int threads) {
  metrics::MetricSuiteOptions options;
  options.accel = inputs.accel;
  options.threads = threads;
  return metrics::ComputeMetricSuite(inputs.Scenes(), options);
}

metrics::MetricSuiteResult ScoreArrays(const ScoreConfig& config) {
  return Score(LoadScoreInputs(config), config.threads);
}

OrderedJson ScoreReport(const metrics::MetricSuiteResult& result, const ScoreInputs& inputs,
                        const ScoreConfig& config) {
  OrderedJson report;
  report["fvmd"] = result.fvmd;
  report["fvmd_s"] = result.fvmd_s;
  report["best_of_k"] = result.best_of_k;
  report["mse_min"] = result.mse_min;
  report["mse_mean"] = result.mse_mean;
  report["mse_meant"] = result.mse_meant;
  if (result.lrtl.has_value()) {
    // nlohmann writes a NaN as null: no object had 8 or more grid points
    report["lrtl"] = *result.lrtl;
  }
  report["kappa"] = result.kappa;
  report["kappa_gt"] = result.kappa_gt;

  // provenance: what was scored and by which build
  OrderedJson cfg;
  cfg["gt"] = config.gt.string();
  cfg["pred"] = config.pred.string();
  cfg["objects"] = config.objects.empty() ? OrderedJson() : OrderedJson(config.objects.string());
  cfg["fvmd_accel"] = metrics::FvmdAccelName(inputs.accel);
  cfg["threads"] = config.threads;
  cfg["scenes"] = inputs.gt.shape[0];
  cfg["gt_samples"] = inputs.gt.shape[1];
  cfg["pred_samples"] = inputs.pred.shape[1];
  cfg["frames"] = inputs.gt.shape[2];
  cfg["grid"] = {inputs.gt.shape[3], inputs.gt.shape[4]};
  if (result.lrtl.has_value()) cfg["lrtl_count"] = result.lrtl_count;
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
