#include "python/py_arrays.h"

namespace ft::python {

py::array ImageToNumpy(Image8&& image) {
  std::vector<py::ssize_t> shape = {image.height, image.width};
  if (image.channels != 1) shape.push_back(image.channels);
  return ToNumpy(std::move(image.pixels), shape);
}

bool KnownDType(const py::array& array, DType* dtype) {
  const py::dtype d = array.dtype();
  if (d.byteorder() == '>') return false;
  const char kind = d.kind();
  const py::ssize_t size = d.itemsize();
  if (kind == 'f' && size == 4) {
    *dtype = DType::kFloat32;
  } else if (kind == 'f' && size == 8) {
    *dtype = DType::kFloat64;
  } else if (kind == 'u' && size == 1) {
    *dtype = DType::kUInt8;
  } else if (kind == 'i' && size == 4) {
    *dtype = DType::kInt32;
  } else if (kind == 'i' && size == 8) {
    *dtype = DType::kInt64;
  } else {
    return false;
  }
  return true;
}

std::string DescribeArray(const py::array& array) {
  std::vector<std::int64_t> shape(array.shape(), array.shape() + array.ndim());
  DType dtype;
  const std::string name =
      KnownDType(array, &dtype) ? DTypeName(dtype) : py::str(array.dtype()).cast<std::string>();
  return name + " " + ShapeToString(shape);
}

benchmarks::ArrayView ViewOf(const py::array& array, DType dtype) {
  benchmarks::ArrayView view;
  view.dtype = dtype;
  view.shape.assign(array.shape(), array.shape() + array.ndim());
  view.data = array.data();
  return view;
}

}  // namespace ft::python
