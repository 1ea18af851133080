#pragma once
// Arrays across the Python boundary: C++ buffers handed to NumPy without a copy (the vector
// moves into a capsule the array owns), NumPy buffers viewed from C++ without a copy.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "benchmarks/scoring/score_arrays.h"
#include "core/png.h"

namespace ft::python {

namespace py = pybind11;

// A NumPy array of `shape` owning `data` (moved, not copied).
template <typename T>
py::array ToNumpy(std::vector<T>&& data, const std::vector<py::ssize_t>& shape) {
  auto* owned = new std::vector<T>(std::move(data));
  py::capsule free(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, owned->data(), free);
}

// An image as [H, W, 3] (RGB) or [H, W] (one channel) uint8, owning its pixels.
py::array ImageToNumpy(Image8&& image);

// The dtype of `array` as the metrics' loaders name it, when it is one of theirs in native
// byte order; false otherwise.
bool KnownDType(const py::array& array, DType* dtype);

// "float32 [2, 3]": a NumPy array's dtype and shape as the C++ messages write them.
std::string DescribeArray(const py::array& array);

// A view of a C-contiguous array of a known dtype (the caller keeps `array` alive).
benchmarks::ArrayView ViewOf(const py::array& array, DType dtype);

}  // namespace ft::python
