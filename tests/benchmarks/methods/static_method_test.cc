// The static method: every point stays at its query position.
#include "benchmarks/methods/static_method.h"

#include <gtest/gtest.h>

#include "tests/benchmarks/methods/method_inputs.h"

namespace ft::benchmarks {
namespace {

using testing::Flat;
using testing::SmallInput;

TEST(StaticMethod, RepeatsTheQueryGrid) {
  const Image8 im = Flat(100);
  const ForecastInput in = SmallInput(im);
  StaticMethod f;
  const std::vector<float> out = f.Predict(in);
  ASSERT_EQ(static_cast<std::int64_t>(out.size()), in.OutputFloats());
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i], in.query[i % in.query.size()]);
}

}  // namespace
}  // namespace ft::benchmarks
