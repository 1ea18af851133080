// futuretracks.write_predictions(): one scene's predictions in the layout run-benchmark's
// external:NAME=DIR method reads, with its checks (benchmarks/external/external_predictions.h).
#include <string>

#include "benchmarks/external/external_layout.h"
#include "benchmarks/external/external_predictions.h"
#include "core/error.h"
#include "dataset/layout.h"
#include "python/bindings.h"
#include "python/py_arrays.h"

namespace ft::python {
namespace {

std::string WritePredictions(const py::object& root_arg, const std::string& split,
                             const py::object& scene, const py::object& tracks) {
  const std::string root = py::module_::import("os").attr("fspath")(root_arg).cast<std::string>();
  const std::string scene_id = py::isinstance<py::int_>(scene) ? dataset::SceneId(scene.cast<int>())
                                                               : scene.cast<std::string>();
  const bool id_ok =
      scene_id.size() == 5 && scene_id.find_first_not_of("0123456789") == std::string::npos;
  if (!id_ok) {
    throw InputError(
        "scene_id: expected a five-digit scene id such as '00003' (or its index), "
        "got '" +
        scene_id + "'");
  }
  const std::string path = benchmarks::ExternalPredictionPath(root, split, scene_id).string();
  py::array a = py::array::ensure(tracks);
  DType dtype;
  if (!a || !KnownDType(a, &dtype) || dtype != DType::kFloat32 || a.ndim() != 5 ||
      a.shape(4) != 2 || a.size() == 0) {
    const std::string got = a ? DescribeArray(a) : std::string("a non-array");
    throw InputError("'" + path + "' (scene " + split + "/" + scene_id + "): got " + got +
                     ", expected float32 [K, T, Gy, Gx, 2]");
  }
  a = py::module_::import("numpy").attr("ascontiguousarray")(a);
  benchmarks::ForecastInput input;
  input.split = split;
  input.scene_id = scene_id;
  input.samples = static_cast<int>(a.shape(0));
  input.frames = static_cast<int>(a.shape(1));
  input.grid_y = static_cast<int>(a.shape(2));
  input.grid_x = static_cast<int>(a.shape(3));
  const float* data = static_cast<const float*>(a.data());
  {
    py::gil_scoped_release release;
    benchmarks::WriteExternalPrediction(root, input, data);
  }
  return path;
}

}  // namespace

void BindPredictions(py::module_& m) {
  m.def("write_predictions", &WritePredictions, py::arg("root"), py::arg("split"),
        py::arg("scene_id"), py::arg("tracks"),
        R"doc(Writes one scene's predicted tracks where run-benchmark's external method reads them.

root:     the predictions folder DIR of --methods external:NAME=DIR (created if missing)
split:    the split name ("eval-id")
scene_id: the five-digit scene id ("00003"), or the scene's index
tracks:   float32 [K, T, Gy, Gx, 2], (x, y) pixels, finite

Writes DIR/<split>/<scene_id>/tracks.npy atomically and returns its path. The checks are
run-benchmark's: float32 of that rank, finite values, and a path that stays inside DIR (no
symlink leading out); a failure raises ValueError naming the file, and nothing is written.
K, T, Gy and Gx are checked against --samples and the split when run-benchmark reads them.)doc");
}

}  // namespace ft::python
