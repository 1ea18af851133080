#pragma once
// `static`: every point stays at its query position in every frame and sample. The baseline
// for "nothing moves"; its kappa is 0 and its MSE is the true motion's energy.
#include "benchmarks/forecaster.h"
#include "benchmarks/forecaster_registry.h"

namespace ft::benchmarks {

class StaticForecaster final : public Forecaster {
 private:
  std::vector<float> DoPredict(const ForecastInput& input) override;
};

// The registry entry: reads nothing but the query grid.
MethodFactory StaticMethod();

}  // namespace ft::benchmarks
