#include "benchmarks/methods/track_model_method.h"

#include "benchmarks/methods/torch_methods.h"
#include "benchmarks/runner/prediction_cache.h"
#include "core/shared_library.h"
#include "dataset/checkpoint_layout.h"

namespace ft::benchmarks {
namespace fs = std::filesystem;

const TorchMethodsApi& TorchMethods() {
  // a failed load throws, and the next call retries
  static const TorchMethodsApi& api = LoadProgramLibraryApi<TorchMethodsApi>(
      kTorchMethodsLibrary, kTorchMethodsEntry, "the LibTorch methods");
  return api;
}

MethodFactory ModelMethod(const std::string& name) {
  MethodFactory f;
  f.rank = 2;
  f.in_default = true;  // runs when its checkpoint exists
  f.resolve = [name](const std::string&, const MethodContext& context) {
    const TorchMethodsApi& torch = TorchMethods();  // loads LibTorch on first use
    const fs::path checkpoint =
        context.checkpoints.empty() ? torch.shipped_checkpoint(name) : context.checkpoints / name;
    ResolvedMethod m = NamedMethod(name);
    // a missing or broken checkpoint, or another model than the name's, fails here
    m.inputs.frame1 = torch.checked_cond_frames(name, checkpoint) >= 2;
    m.make = [checkpoint, &torch] { return torch.make_forecaster(checkpoint); };
    m.trained_on = dataset::DataIdentity::OfCheckpoint(checkpoint);
    m.cache_key_fields = [checkpoint](const ForecastInput&) {
      return OrderedJson{{"checkpoint",
                          {{"dir", checkpoint.string()},
                           {"config", FileStamp(dataset::CheckpointConfigFile(checkpoint))},
                           {"weights", FileStamp(dataset::CheckpointWeightsFile(checkpoint))}}}};
    };
    return m;
  };
  return f;
}

}  // namespace ft::benchmarks
