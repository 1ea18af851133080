// futuretracks.score(): `run-benchmark score` on arrays in memory (or .npy paths), the same
// checks in the same order, the same report. C-contiguous float32 arrays are read in place;
// the GIL is released while the inputs are checked and the metrics computed.
#include <optional>
#include <string>

#include "benchmarks/scoring/score_arrays.h"
#include "core/error.h"
#include "core/npy.h"
#include "metrics/metric_columns.h"
#include "python/bindings.h"
#include "python/py_arrays.h"

namespace ft::python {
namespace {

// One input: a .npy path, or an array viewed where it lies (a copy only when its layout or
// byte order needs one).
struct ScoreInput {
  std::string path;
  py::array array;
  DType dtype = DType::kFloat32;
  bool known = false;
  std::string name;         // how messages name it
  std::string description;  // dtype and shape, for messages (made while holding the GIL)
};

ScoreInput MakeInput(const py::object& obj, const char* arg, const char* flag) {
  ScoreInput in;
  if (py::isinstance<py::str>(obj) || py::hasattr(obj, "__fspath__")) {
    in.path = py::module_::import("os").attr("fspath")(obj).cast<std::string>();
    in.name = benchmarks::ScoreInputName(in.path, flag);
    return in;
  }
  in.array = py::array::ensure(obj);
  if (!in.array) throw py::type_error(std::string(arg) + ": expected a NumPy array or a path");
  in.name = arg;
  const py::dtype d = in.array.dtype();
  const bool numeric = d.kind() == 'f' || d.kind() == 'i' || d.kind() == 'u';
  const bool c_order = (in.array.flags() & py::array::c_style) != 0;
  if (numeric && (!c_order || d.byteorder() == '>')) {
    // the same values, C order, native byte order
    const py::object native = d.attr("newbyteorder")("=");
    in.array = py::module_::import("numpy").attr("ascontiguousarray")(in.array, native);
  }
  in.known = KnownDType(in.array, &in.dtype);
  in.description = DescribeArray(in.array);
  return in;
}

// The view of a loaded input: the file read into `storage`, or the caller's array. Runs
// without the GIL: touches no Python object but the array's own fields.
benchmarks::ArrayView Load(const ScoreInput& in, NpyArray* storage, const char* what) {
  if (!in.path.empty()) {
    *storage = ReadNpy(in.path);
    return benchmarks::ViewOf(*storage);
  }
  if (!in.known) {
    throw InputError(in.name + ": expected " + what + ", got " + in.description);
  }
  return ViewOf(in.array, in.dtype);
}

py::object Score(const py::object& gt, const py::object& pred, const py::object& objects,
                 const std::string& fvmd_accel, int threads, const py::object& clip_frame,
                 double clip_margin) {
  const ScoreInput g = MakeInput(gt, "gt", "--gt");
  const ScoreInput p = MakeInput(pred, "pred", "--pred");
  std::optional<ScoreInput> o;
  if (!objects.is_none()) o = MakeInput(objects, "objects", "--objects");

  benchmarks::ScoreConfig config;
  config.gt = g.path;
  config.pred = p.path;
  if (o) config.objects = o->path.empty() ? "<array>" : o->path;
  config.fvmd_accel = fvmd_accel;
  config.threads = threads;
  if (!clip_frame.is_none()) {
    const py::sequence size = clip_frame.cast<py::sequence>();
    if (size.size() != 2) throw py::type_error("clip_frame: expected (W, H) in pixels");
    config.clip = benchmarks::ClipSpec{size[0].cast<int>(), size[1].cast<int>(), clip_margin};
  }
  std::string report;
  {
    py::gil_scoped_release release;
    // the checks of benchmarks::LoadScoreInputs, in its order
    constexpr const char* kTracks = "a float32 array [S, K, T, Gy, Gx, 2]";
    benchmarks::ScoreInputs in;
    in.accel = benchmarks::CheckScoreOptions(fvmd_accel, threads);
    in.clip = benchmarks::ScoreClipWindow(config.clip);
    in.gt_view = Load(g, &in.gt, kTracks);
    benchmarks::ValidateTrackArray(in.gt_view, g.name);
    in.pred_view = Load(p, &in.pred, kTracks);
    benchmarks::ValidateTrackArray(in.pred_view, p.name);
    benchmarks::CheckSameTrackGrid(in.pred_view, p.name, in.gt_view, g.name);
    if (o) {
      NpyArray storage;
      in.objects = benchmarks::CheckedObjectIds(
          Load(*o, &storage, "an integer array (uint8, int32 or int64) [S, Gy, Gx]"), o->name,
          in.gt_view);
    }
    const metrics::MetricSuiteResult result = benchmarks::Score(in, threads);
    OrderedJson json = benchmarks::ScoreReport(result, in, config);
    // arrays have no path
    if (g.path.empty()) json["config"]["gt"] = nullptr;
    if (p.path.empty()) json["config"]["pred"] = nullptr;
    if (o && o->path.empty()) json["config"]["objects"] = nullptr;
    report = json.dump();
  }
  return JsonToPython(report);
}

// The metric column table, as a list of dicts.
py::list Columns() {
  py::list out;
  for (const metrics::MetricColumn& c : metrics::MetricColumns()) {
    py::dict d;
    d["key"] = c.key;
    d["title"] = c.title;
    d["unit"] = c.unit;
    d["better"] = c.better == metrics::Better::kLower ? "lower"
                  : c.better == metrics::Better::kMatchReference
                      ? "match " + std::string(c.reference)
                      : "reference";
    d["interval"] = c.per_scene;
    d["table"] = c.table_position >= 0;
    out.append(d);
  }
  return out;
}

}  // namespace

void BindScore(py::module_& m) {
  m.def("metric_columns", &Columns,
        R"doc(The metrics score() and the leaderboard report, in their key order: a list of dicts
with key, title, unit, better ("lower", "match kappa_gt" or "reference"), interval (a per-scene
mean, so the leaderboard gives it a 95 % interval) and table (a column of the leaderboard's
tables).)doc");
  m.def("score", &Score, py::arg("gt"), py::arg("pred"), py::arg("objects") = py::none(),
        py::arg("fvmd_accel") = "reference", py::arg("threads") = 0,
        py::arg("clip_frame") = py::none(), py::arg("clip_margin") = 1.0,
        R"doc(Scores predicted track grids against the true futures: run-benchmark score in memory.

gt:      float32 [S, K_gt, T, Gy, Gx, 2], the true futures (pixels), or a .npy path
pred:    float32 [S, K_pred, T, Gy, Gx, 2], the method's samples (K may differ), or a path
objects: optional integer [S, Gy, Gx] (uint8, int32 or int64) frame-0 object ids (0 = floor),
         or a path; enables lrtl
fvmd_accel: "reference" (the public code) or "second-difference" (the paper's text)
threads: worker threads, 0 = all cores (the result is the same for any count)
clip_frame: optional (W, H), the arrays' frame size in pixels: clamps every coordinate of both
         sides to the frame extended by clip_margin frame sizes on every side before scoring
         (the leaderboard's out-of-frame convention; --clip-frame W,H --clip-margin M)

Returns the dict `run-benchmark score --json` writes, bit for bit: the keys of metric_columns()
in order (fvmd, fvmd_s, best_of_k, mse_min, mse_mean, mse_meant, lrtl with objects (None when
no object has 8 grid points), kappa, kappa_gt, energy_distance), and "config" (inputs, shapes,
version; an array input's path is None).
C-contiguous float32 arrays (NumPy, or anything NumPy views without a copy, such as a CPU
torch tensor) are read in place; the GIL is released while the inputs are checked and the
metrics computed. Bad input raises ValueError with the command's message (an array named by
its argument, a path as the command names it); an unreadable file raises OSError.)doc");
}

}  // namespace ft::python
