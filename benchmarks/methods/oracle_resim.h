#pragma once
// `oracle-resim:<engine>`: a privileged oracle. It reads the scene's true initial state
// (scene.json), draws K fresh initial velocities from the scene's velocity law, simulates them
// with `engine` and renders exact tracks, exactly as the dataset generator makes the ground
// truth but from a disjoint seed stream. With the data's own engine it samples the true
// distribution of futures: the ground-truth-vs-ground-truth floor of every metric. With the
// other engine it measures the gap between the engines.
#include <cstdint>
#include <memory>
#include <string>

#include "benchmarks/methods/forecast_method.h"
#include "benchmarks/methods/method_registry.h"

namespace ft::sim {
class Engine;
}

namespace ft::benchmarks {

// Future k of the oracle's draws uses sim::RollOutFuture(..., k, ..., stream_offset) with
// stream_offset = kOracleStreamBase * (1 + input.seed % 1024): never one of the ground truth's
// future indices 0..2^32-1, and different for different benchmark seeds.
inline constexpr std::uint64_t kOracleStreamBase = std::uint64_t{1} << 32;

class OracleResimMethod final : public ForecastMethod {
 public:
  // Throws ft::InputError listing the compiled-in engines if `engine` is not one of them.
  explicit OracleResimMethod(const std::string& engine);
  ~OracleResimMethod() override;

 private:
  std::vector<float> DoPredict(const ForecastInput& input) override;

  std::unique_ptr<sim::Engine> engine_;
};

// The registry entry `oracle-resim:<engine>`: privileged (reads the true scene), the
// ground-truth floor on data simulated with `engine`.
MethodFactory OracleMethod(const std::string& engine);

}  // namespace ft::benchmarks
