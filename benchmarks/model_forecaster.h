#pragma once
// The built-in LibTorch forecasters (`forecaster`, `regression`, `raw-flow`) as benchmark
// methods: a checkpoint folder loaded through model::TrackModel (model/track_model.h), sampled
// from frame 0 (and frame 1 when the checkpoint was trained with two conditioning frames).
// Compiled only when the build has LibTorch (FT_WITH_TORCH). The registry entry itself needs no
// LibTorch: resolving it loads libft_torch_methods.so (benchmarks/torch_methods.h).
#include <string>

#include "benchmarks/forecaster_registry.h"

namespace ft::benchmarks {

// The registry entry for model variant `variant` ("forecaster", "regression", "raw-flow"). Its
// resolver loads the LibTorch methods' library (an ft::IoError naming it when it cannot), then
// loads <context.checkpoints>/<variant> when context.checkpoints is set, else the shipped
// checkpoint (model::ShippedCheckpoint: <share>/futuretracks/checkpoints/<variant>); a missing
// or broken checkpoint is an ft::InputError naming it. A scene's cache key holds the
// checkpoint's folder and its files' sizes and modification times.
MethodFactory ModelMethod(const std::string& variant);

}  // namespace ft::benchmarks
