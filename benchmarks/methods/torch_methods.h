#pragma once
// The LibTorch methods (`forecaster`, `forecaster-2f`, `regression`, `raw-flow`) live in their
// own shared library, libft_torch_methods.so (torch_methods_library.cc with ft::model and
// LibTorch), loaded on demand (core/shared_library.h) when one of these methods is resolved, so
// that a program linking ft::benchmarks loads and initialises LibTorch only then: --version,
// --help, --list and `run-benchmark score` never do.
#include <filesystem>
#include <memory>
#include <string>

#include "benchmarks/methods/forecast_method.h"

namespace ft::benchmarks {

// What the library provides: the built-in forecaster's checkpoints as benchmark forecasters.
struct TorchMethodsApi {
  // The shipped checkpoint folder of method `name` (model::ShippedCheckpoint); ft::InputError
  // for a name that is not shipped, ft::IoError when no shared data folder exists.
  std::filesystem::path (*shipped_checkpoint)(const std::string& name);
  // Loads the checkpoint, checks that it holds the model shipped under `name` (its variant and
  // conditioning frames, model::CheckShippedModel) and returns how many frames it conditions
  // on (1: frame 0; 2: frames 0 and 1); ft::InputError naming the folder when it is missing,
  // broken or another model.
  int (*checked_cond_frames)(const std::string& name, const std::filesystem::path& checkpoint);
  // A forecaster sampling the checkpoint (model::TrackModel).
  std::unique_ptr<ForecastMethod> (*make_forecaster)(const std::filesystem::path& checkpoint);
};

// The library's file and the function it exports: const TorchMethodsApi* (void).
inline constexpr const char* kTorchMethodsLibrary = "libft_torch_methods.so";
inline constexpr const char* kTorchMethodsEntry = "ft_torch_methods_api";

// Loads the library on first use (thread-safe) and returns its functions; ft::IoError (exit 2)
// naming the library's path and why when it cannot be loaded (ft::LoadProgramLibrary).
const TorchMethodsApi& TorchMethods();

}  // namespace ft::benchmarks
