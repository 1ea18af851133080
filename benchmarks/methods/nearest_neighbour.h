#pragma once
// `nearest-neighbour`: retrieval baseline. The training scenes are indexed by a thumbnail of
// their frame 0; a query scene's K samples are its K nearest training scenes (Euclidean
// distance between thumbnails; ties by scene order), each contributing the displacements of
// its first future's tracks, X_n[t, g] - X_n[0, g], added to the query grid point by point
// (grid point g of the training scene moves the query's grid point g). With fewer training
// scenes than K the neighbour list repeats from the nearest.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "benchmarks/methods/forecast_method.h"
#include "benchmarks/methods/method_registry.h"
#include "dataset/manifest.h"

namespace ft::benchmarks {

// Thumbnail side (px) of the retrieval feature: kThumbSide^2 x 3 area-averaged RGB values.
inline constexpr int kThumbSide = 16;

// kThumbSide x kThumbSide x 3 area averages of an RGB image, values in 0..1.
std::vector<float> Thumbnail(const Image8& image);

// The training split, loaded once and shared read-only by every worker's forecaster.
struct TrainIndex {
  std::string split;
  int frames = 0;
  int grid_y = 0;
  int grid_x = 0;
  std::vector<std::string> ids;                   // scene ids, in split order
  std::vector<std::vector<float>> thumbs;         // per scene: Thumbnail(image.png)
  std::vector<std::vector<float>> displacements;  // per scene: [T, Gy, Gx, 2], px

  // The `k` nearest scenes to `thumb` (indices into ids), nearest first, repeating when k
  // exceeds the scene count.
  std::vector<int> Nearest(const std::vector<float>& thumb, int k) const;
};

// Loads split `split` of the dataset `manifest` describes: image.png and future 0 of
// tracks.npy of every scene. Throws ft::InputError naming the file if the split is missing or
// malformed.
std::shared_ptr<const TrainIndex> LoadTrainIndex(const dataset::Manifest& manifest,
                                                 const std::string& split);

class NearestNeighbourMethod final : public ForecastMethod {
 public:
  explicit NearestNeighbourMethod(std::shared_ptr<const TrainIndex> index)
      : index_(std::move(index)) {}

 private:
  std::vector<float> DoPredict(const ForecastInput& input) override;

  std::shared_ptr<const TrainIndex> index_;
};

// The registry entry: retrieves from split context.train_split of context.data, loaded once
// when the method resolves; a scene's cache key names that split.
MethodFactory NearestNeighbourEntry();

}  // namespace ft::benchmarks
