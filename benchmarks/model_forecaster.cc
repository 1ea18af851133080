#include "benchmarks/model_forecaster.h"

#include "benchmarks/prediction_cache.h"
#include "core/error.h"
#include "dataset/layout.h"
#include "model/track_model.h"

namespace ft::benchmarks {
namespace fs = std::filesystem;

namespace {

class ModelForecaster final : public Forecaster {
 public:
  explicit ModelForecaster(const fs::path& checkpoint)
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

}  // namespace

MethodFactory ModelMethod(const std::string& variant) {
  MethodFactory f;
  f.in_default = true;  // runs when its checkpoint exists
  f.resolve = [variant](const std::string&, const MethodContext& context) {
    const fs::path checkpoint = context.checkpoints.empty()
                                    ? model::ShippedCheckpoint(model::VariantFromName(variant))
                                    : context.checkpoints / variant;
    ResolvedMethod m = NamedMethod(variant);
    // a missing or broken checkpoint fails here
    m.inputs.frame1 = model::TrackModel::Load(checkpoint).cond_frames() >= 2;
    m.make = [checkpoint] { return std::make_unique<ModelForecaster>(checkpoint); };
    m.cache_key_fields = [checkpoint](const ForecastInput&) {
      return OrderedJson{{"checkpoint",
                          {{"dir", checkpoint.string()},
                           {"config", FileStamp(checkpoint / "config.json")},
                           {"weights", FileStamp(checkpoint / "weights.pt")}}}};
    };
    return m;
  };
  return f;
}

}  // namespace ft::benchmarks
