// futuretracks.trained_on(): what a forecaster checkpoint was trained on, read from its
// config.json without LibTorch (dataset/data_identity.h), so it is there in every build.
#include <pybind11/pybind11.h>

#include <string>

#include "dataset/data_identity.h"
#include "python/bindings.h"

namespace py = pybind11;

namespace ft::python {
namespace {

py::object TrainedOn(const py::object& checkpoint) {
  const std::string dir = py::module_::import("os").attr("fspath")(checkpoint).cast<std::string>();
  const dataset::DataIdentity id = dataset::DataIdentity::OfCheckpoint(dir);
  // the form of leaderboard.json's trained_on; what an older record lacks is None
  OrderedJson j = id.ToJson();
  j["recorded"] = id.recorded;
  if (!id.recorded) {
    for (const char* unknown : {"preset", "engine", "resolution", "grid", "frames"})
      j[unknown] = nullptr;
  }
  return JsonToPython(j.dump());
}

}  // namespace

void BindCheckpoint(py::module_& m) {
  m.def("trained_on", &TrainedOn, py::arg("checkpoint"),
        R"doc(What a forecaster checkpoint was trained on: its training split's data identity.

checkpoint: a checkpoint folder (holding config.json), e.g. model/checkpoints/forecaster

Returns {"version", "preset", "engine", "resolution", "grid", "frames", "recorded"}: the
generator version of the training split's dataset.json and the split's preset, engine,
resolution (px), grid (G) and frames (T), as train-forecaster recorded them. A checkpoint
trained before the record held them gives its training tool's version, recorded False and
None for the rest. Reads config.json only (no LibTorch needed). ValueError naming the file
for a folder without config.json or a config.json that is not a forecaster checkpoint's.)doc");
}

}  // namespace ft::python
