#pragma once
// The parts of the extension module futuretracks._core, one file each.
#include <pybind11/pybind11.h>

namespace ft::python {

void BindScore(pybind11::module_& m);        // score()
void BindDataset(pybind11::module_& m);      // _Dataset, _SceneFiles (open_dataset's reader)
void BindGenerate(pybind11::module_& m);     // generate_scene()
void BindPredictions(pybind11::module_& m);  // write_predictions()
void BindCheckpoint(pybind11::module_& m);   // trained_on()

// json.loads(text): JSON made by the C++ writers as a Python dict, with the values the file
// would give json.load.
pybind11::object JsonToPython(const std::string& text);

}  // namespace ft::python
