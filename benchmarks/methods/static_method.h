#pragma once
// `static`: every point stays at its query position in every frame and sample. The baseline
// for "nothing moves"; its kappa is 0 and its MSE is the true motion's energy.
#include "benchmarks/methods/forecast_method.h"
#include "benchmarks/methods/method_registry.h"

namespace ft::benchmarks {

class StaticMethod final : public ForecastMethod {
 private:
  std::vector<float> DoPredict(const ForecastInput& input) override;
};

// The registry entry: reads nothing but the query grid.
MethodFactory StaticEntry();

}  // namespace ft::benchmarks
