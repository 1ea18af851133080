// The forecasting-method interface: the contract Predict() checks around every method.
#include "benchmarks/methods/forecast_method.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "tests/benchmarks/methods/method_inputs.h"

namespace ft::benchmarks {
namespace {

using testing::Flat;
using ::testing::HasSubstr;
using testing::SmallInput;
using ::testing::ThrowsMessage;

// A method returning what it is given, to check the contract Predict() holds it to.
class Returns final : public ForecastMethod {
 public:
  explicit Returns(std::vector<float> out) : out_(std::move(out)) {}

 private:
  std::vector<float> DoPredict(const ForecastInput&) override { return out_; }
  std::vector<float> out_;
};

TEST(ForecastMethod, PredictHoldsTheMethodToTheOutputContract) {
  const Image8 im = Flat(100);
  const ForecastInput in = SmallInput(im);
  EXPECT_EQ(in.OutputFloats(), 2 * 3 * 4 * 4 * 2);
  EXPECT_EQ(in.OutputShapeString(), "[2, 3, 4, 4, 2]");
  const std::vector<float> good(static_cast<std::size_t>(in.OutputFloats()), 1.5f);
  EXPECT_EQ(Returns(good).Predict(in), good);

  std::vector<float> short_by_one(good.begin(), good.end() - 1);
  EXPECT_THAT([&] { Returns(short_by_one).Predict(in); },
              ThrowsMessage<InternalError>(HasSubstr("expected [2, 3, 4, 4, 2]")));
  std::vector<float> nan = good;
  nan[7] = std::nanf("");
  EXPECT_THAT([&] { Returns(nan).Predict(in); },
              ThrowsMessage<InternalError>(HasSubstr("non-finite value at flat index 7")));
}

TEST(ForecastMethod, PredictRefusesAnInputOutsideItsContract) {
  const Image8 im = Flat(100);
  const std::vector<float> good(2 * 3 * 4 * 4 * 2, 1.5f);
  ForecastInput in = SmallInput(im);
  in.frame0 = nullptr;
  EXPECT_THROW(Returns(good).Predict(in), InternalError);
  in = SmallInput(im);
  in.query.pop_back();
  EXPECT_THROW(Returns(good).Predict(in), InternalError);
  in = SmallInput(im);
  in.frames = 1;
  EXPECT_THROW(Returns(good).Predict(in), InternalError);
}

}  // namespace
}  // namespace ft::benchmarks
