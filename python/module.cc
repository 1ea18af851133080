// futuretracks._core: the C++ library behind the Python package futuretracks (python/
// futuretracks/__init__.py re-exports it). Errors: ft::InputError becomes ValueError and
// ft::IoError OSError, each with the message the command-line tools print.
#include <pybind11/pybind11.h>

#include <filesystem>

#include "core/error.h"
#include "core/version.h"
#include "python/bindings.h"

namespace py = pybind11;

namespace ft::python {

py::object JsonToPython(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

}  // namespace ft::python

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "futuretracks' C++ core: scoring, dataset files, scene generation and checkpoint records.";
  m.attr("__version__") = ft::kVersion;
  m.attr("git_commit") = ft::kGitCommit;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ft::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const ft::IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  ft::python::BindScore(m);
  ft::python::BindDataset(m);
  ft::python::BindGenerate(m);
  ft::python::BindPredictions(m);
  ft::python::BindCheckpoint(m);
}
