// libft_torch_methods.so: the built-in LibTorch forecaster as the benchmark's ForecastMethod
// (benchmarks/methods/torch_methods.h). Only the entry point is exported; the static libraries
// linked in (ft::model, ft::dataset, ft::core) stay private to the library.
#include "benchmarks/methods/torch_methods.h"
#include "core/error.h"
#include "core/shared_library.h"
#include "core/version.h"
#include "dataset/layout.h"
#include "model/track_model.h"

namespace ft::benchmarks {
namespace fs = std::filesystem;

namespace {

class TrackModelMethod final : public ForecastMethod {
 public:
  explicit TrackModelMethod(const fs::path& checkpoint)
      : model_(model::TrackModel::Load(checkpoint)), checkpoint_(checkpoint) {}

 private:
  std::vector<float> DoPredict(const ForecastInput& input) override {
    model_.CheckCompatible(input.frames, input.grid_y, input.grid_x, input.camera.width);
    if (model_.cond_frames() >= 2) {
      if (input.frame1 == nullptr) {
        throw InputError("checkpoint '" + checkpoint_.string() +
                         "' conditions on frames 0 and 1; scene " + input.split + "/" +
                         input.scene_id + " has no " + dataset::FrameRgbPath(0, 1).string() +
                         " (generate with --frames all)");
      }
      return model_.Sample(std::vector<Image8>{*input.frame0, *input.frame1}, input.samples,
                           input.seed);
    }
    return model_.Sample(*input.frame0, input.samples, input.seed);
  }

  model::TrackModel model_;
  fs::path checkpoint_;
};

fs::path ShippedCheckpoint(const std::string& name) { return model::ShippedCheckpoint(name); }

int CheckedCondFrames(const std::string& name, const fs::path& checkpoint) {
  const model::TrackModel m = model::TrackModel::Load(checkpoint);
  model::CheckShippedModel(model::FindShippedModel(name), m.config(), checkpoint);
  return m.cond_frames();
}

std::unique_ptr<ForecastMethod> MakeTrackModelMethod(const fs::path& checkpoint) {
  return std::make_unique<TrackModelMethod>(checkpoint);
}

const TorchMethodsApi kApi{&ShippedCheckpoint, &CheckedCondFrames, &MakeTrackModelMethod};

}  // namespace

}  // namespace ft::benchmarks

FT_LIBRARY_EXPORT const char* ft_library_version() { return ft::kVersion; }

FT_LIBRARY_EXPORT const ft::benchmarks::TorchMethodsApi* ft_torch_methods_api() {
  return &ft::benchmarks::kApi;
}
