#pragma once
// The built-in LibTorch forecasters (`forecaster`, `forecaster-2f`, `regression`, `raw-flow`) as
// benchmark methods: a checkpoint folder loaded through model::TrackModel (model/track_model.h),
// sampled from frame 0 (and frame 1 when the checkpoint conditions on two frames). Compiled only
// when the build has LibTorch (FT_WITH_TORCH). The registry entry itself needs no LibTorch:
// resolving it loads libft_torch_methods.so (benchmarks/methods/torch_methods.h).
#include <string>

#include "benchmarks/methods/method_registry.h"

namespace ft::benchmarks {

// The registry entry for the shipped method `name` ("forecaster", "forecaster-2f",
// "regression", "raw-flow": model/shipped_models.h). Its resolver loads the LibTorch
// methods' library (an ft::IoError naming it when it cannot), then loads
// <context.checkpoints>/<name> when context.checkpoints is set, else the shipped checkpoint
// (model::ShippedCheckpoint: <share>/futuretracks/checkpoints/<name>); a missing or broken
// checkpoint, or one holding another model than `name` stands for (another variant, or another
// number of conditioning frames), is an ft::InputError naming it. A method whose checkpoint
// conditions on frames 0 and 1 reads frame 1 (MethodInputs::frame1). A scene's cache key holds
// the checkpoint's folder and its files' sizes and modification times.
MethodFactory ModelMethod(const std::string& name);

}  // namespace ft::benchmarks
