#include "benchmarks/methods/forecast_method.h"

#include <cmath>

#include "core/error.h"

namespace ft::benchmarks {

std::int64_t ForecastInput::OutputFloats() const {
  return std::int64_t{samples} * frames * grid_y * grid_x * 2;
}

std::string ForecastInput::OutputShapeString() const {
  return "[" + std::to_string(samples) + ", " + std::to_string(frames) + ", " +
         std::to_string(grid_y) + ", " + std::to_string(grid_x) + ", 2]";
}

std::vector<float> ForecastMethod::Predict(const ForecastInput& input) {
  // the input contract
  FT_CHECK_MSG(input.frame0 != nullptr && input.frame0->channels == 3,
               "benchmarks::ForecastMethod::Predict(): frame 0 must be an RGB image");
  FT_CHECK(input.frames >= 2 && input.grid_x > 0 && input.grid_y > 0 && input.samples > 0);
  FT_CHECK(input.query.size() == static_cast<std::size_t>(input.grid_y) * input.grid_x * 2);

  std::vector<float> out = DoPredict(input);

  // the output contract
  FT_CHECK_MSG(static_cast<std::int64_t>(out.size()) == input.OutputFloats(),
               "benchmarks::ForecastMethod::Predict(): scene "
                   << input.split << "/" << input.scene_id << ": got " << out.size()
                   << " floats, expected " << input.OutputShapeString());
  for (std::size_t i = 0; i < out.size(); ++i) {
    FT_CHECK_MSG(std::isfinite(out[i]), "benchmarks::ForecastMethod::Predict(): scene "
                                            << input.split << "/" << input.scene_id
                                            << ": non-finite value at flat index " << i);
  }
  return out;
}

}  // namespace ft::benchmarks
