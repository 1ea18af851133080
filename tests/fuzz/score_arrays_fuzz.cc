// The array checks of `run-benchmark score` (benchmarks/scoring/score_arrays.h): the bytes are one
// .npy, checked as --gt/--pred tracks (and against a valid ground truth of S=1, T=16, 4x4) and as
// --objects ids for that ground truth.
#include <vector>

#include "benchmarks/scoring/score_arrays.h"
#include "tests/fuzz/fuzz_target.h"

FT_FUZZ_TARGET(score_arrays) {
  static const std::vector<float> gt_data(1 * 2 * 16 * 4 * 4 * 2, 1.0f);
  ft::benchmarks::ArrayView gt;
  gt.dtype = ft::DType::kFloat32;
  gt.shape = {1, 2, 16, 4, 4, 2};
  gt.data = gt_data.data();
  ft::fuzz::ExpectRefusal([&] {
    const ft::NpyArray array = ft::DecodeNpy(std::string(ft::fuzz::AsText(data, size)), "fuzz.npy");
    const ft::benchmarks::ArrayView view = ft::benchmarks::ViewOf(array);
    ft::fuzz::ExpectRefusal([&] {
      ft::benchmarks::ValidateTrackArray(view, "'fuzz.npy' (--pred)");
      ft::benchmarks::CheckSameTrackGrid(view, "'fuzz.npy' (--pred)", gt, "'gt.npy' (--gt)");
    });
    ft::benchmarks::CheckedObjectIds(view, "'fuzz.npy' (--objects)", gt);
  });
}
