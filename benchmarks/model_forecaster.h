#pragma once
// The built-in LibTorch forecasters (`forecaster`, `regression`, `raw-flow`) as benchmark
// methods: a checkpoint folder loaded through model::TrackModel (model/track_model.h), sampled
// from frame 0 (and frame 1 when the checkpoint was trained with two conditioning frames).
// Compiled only when the build has LibTorch (FT_WITH_TORCH and the ft::model target).
#include <memory>
#include <string>

#include "benchmarks/forecaster.h"
#include "benchmarks/forecaster_registry.h"

namespace ft::benchmarks {

// The registry entry for model variant `variant` ("forecaster", "regression", "raw-flow"). It
// loads <context.checkpoints>/<variant> when context.checkpoints is set, else the checkpoint
// shipped in the source tree; a missing or broken checkpoint is an ft::InputError naming it.
MethodFactory ModelMethod(const std::string& variant);

}  // namespace ft::benchmarks
