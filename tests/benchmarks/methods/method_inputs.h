#pragma once
// Small inputs shared by the tests of the forecasting methods: a flat 32 x 32 frame and the
// input of one scene of T = 3 frames, a 4 x 4 query grid and K = 2 samples.
#include <cstdint>

#include "benchmarks/methods/forecast_method.h"
#include "core/query_grid.h"

namespace ft::benchmarks::testing {

inline ForecastInput SmallInput(const Image8& frame0) {
  ForecastInput in;
  in.split = "eval-id";
  in.scene_id = "00000";
  in.frame0 = &frame0;
  in.camera.width = in.camera.height = 32;
  in.frames = 3;
  in.grid_y = in.grid_x = 4;
  in.query = QueryGrid{32, 32, 4, 4}.Points();
  in.samples = 2;
  return in;
}

inline Image8 Flat(std::uint8_t value) {
  Image8 im;
  im.width = im.height = 32;
  im.channels = 3;
  im.pixels.assign(32 * 32 * 3, value);
  return im;
}

}  // namespace ft::benchmarks::testing
