// The .npy reader (core/npy.h): header, dtype, shape and payload checks.
#include "core/npy.h"
#include "tests/fuzz/fuzz_target.h"

FT_FUZZ_TARGET(npy) {
  ft::fuzz::ExpectRefusal([&] {
    const ft::NpyArray array = ft::DecodeNpy(std::string(ft::fuzz::AsText(data, size)), "fuzz.npy");
    const std::int64_t n = array.NumElements();
    if (n > 0) ft::FlatIndexToString(n - 1, array.shape);
    ft::ShapeToString(array.shape);
  });
}
