#pragma once
// The forecasting-method interface of the benchmark (docs/benchmark.md): from what a camera saw
// at frame 0 (and optionally frame 1) a method draws K futures of a dense grid of point tracks.
//
// Contract (checked by ForecastMethod::Predict, the public non-virtual entry point):
// - input: frame 0 RGB (W x H), optionally frame 1, the camera, the query grid (Gy x Gx
//   points, pixel positions), T frames to forecast, K samples and a seed;
// - output: float32 [K, T, Gy, Gx, 2], (x, y) pixel coordinates in the image convention of
//   docs/format.md (x right, y down, pixel centres at +0.5), finite everywhere; frame 0 is the
//   query grid as the method reproduces it (metrics skip it where docs/metrics.md says so);
// - the same input and seed give the same output.
// A *privileged* forecaster (an oracle) additionally reads the true scene description
// (scene.json); leaderboards mark its rows. A forecaster object is used from one thread at a
// time; the runner makes one per worker thread.
#include <cstdint>
#include <string>
#include <vector>

#include "core/png.h"
#include "core/query_grid.h"
#include "scenes/scene_spec.h"

namespace ft::benchmarks {

// One scene to forecast. Pointers are non-owning and outlive the Predict() call.
struct ForecastInput {
  std::string split;                         // "eval-id"
  std::string scene_id;                      // "00003"
  const Image8* frame0 = nullptr;            // RGB, width x height of the camera
  const Image8* frame1 = nullptr;            // RGB frame 1 of the first true future, or null
  scenes::CameraSpec camera;                 // intrinsics, pose, resolution
  int frames = 0;                            // T (frame 0 included)
  int grid_y = 0;                            // Gy
  int grid_x = 0;                            // Gx
  std::vector<float> query;                  // [Gy, Gx, 2] query positions, px (QueryGrid)
  int samples = 0;                           // K
  std::uint64_t seed = 0;                    // per (benchmark seed, split, scene)
  const scenes::SceneSpec* scene = nullptr;  // the true scene: privileged forecasters only

  // Floats in the expected output, K * T * Gy * Gx * 2.
  std::int64_t OutputFloats() const;
  // "[K, T, Gy, Gx, 2]" with the numbers filled in.
  std::string OutputShapeString() const;
};

class ForecastMethod {
 public:
  virtual ~ForecastMethod() = default;
  ForecastMethod(const ForecastMethod&) = delete;
  ForecastMethod& operator=(const ForecastMethod&) = delete;

  // Draws input.samples futures: float32 [K, T, Gy, Gx, 2] pixels. Checks the input and the
  // output's size and finiteness; throws ft::InputError for bad inputs (e.g. a prediction file that
  // does not fit) and ft::InternalError when the method breaks the contract.
  std::vector<float> Predict(const ForecastInput& input);

 protected:
  ForecastMethod() = default;

 private:
  virtual std::vector<float> DoPredict(const ForecastInput& input) = 0;
};

}  // namespace ft::benchmarks
