#pragma once
// The closed list of forecasters the benchmark can run (SPEC section 6), in one place
// (forecaster_registry.cc). A method is named on the command line by a spec:
//   static | nearest-neighbour | oracle-resim:bullet | oracle-resim:ode
//   | external:<name>=<dir>
//   | forecaster | regression | raw-flow                  (builds with LibTorch)
// Resolving a spec does the one-time work (load a training index, check a folder or a
// checkpoint) and returns a ResolvedMethod that makes one Forecaster per worker thread.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "benchmarks/forecaster.h"
#include "core/registry.h"

namespace ft::benchmarks {

// What resolving a method may need from the run.
struct MethodContext {
  std::filesystem::path data;         // dataset root (holds dataset.json)
  std::string train_split = "train";  // for methods that learn or retrieve from data
  std::filesystem::path checkpoints;  // LibTorch methods: <checkpoints>/<variant>; empty:
                                      // the checkpoints shipped in the source tree
};

// A method ready to run.
struct ResolvedMethod {
  std::string spec;  // as given: "external:mine=/preds"
  std::string name;  // as reported: "external:mine"
  std::string slug;  // file-name safe: "external_mine"
  std::string description;
  bool privileged = false;
  std::string engine;  // oracle-resim's engine, else empty
  // Extra cache-key material (e.g. external file stamps are added per scene by the runner).
  bool reads_files = false;   // external predictions: the cache key includes the file's stamp
  std::filesystem::path dir;  // external: the predictions folder
  std::filesystem::path checkpoint;  // LibTorch methods: the checkpoint folder (cache key)
  // Makes a fresh forecaster; called once per worker thread.
  std::function<std::unique_ptr<Forecaster>()> make;
};

// One registry entry: how to resolve a spec of this kind.
struct MethodFactory {
  // true for entries whose spec carries an argument (external:<name>=<dir>)
  bool takes_argument = false;
  // run by the embedded default when it resolves (needs nothing the default data lacks)
  bool in_default = false;
  std::function<ResolvedMethod(const std::string& argument, const MethodContext& context)> resolve;
};

// Every method compiled into this build, sorted by name. The external entry is listed as
// "external:<name>=<dir>".
const Registry<MethodFactory>& Methods();

// Resolves a spec; throws ft::InputError listing the valid names for an unknown one, and
// for a malformed argument or a missing resource (training split, folder, checkpoint).
ResolvedMethod ResolveMethod(const std::string& spec, const MethodContext& context);

// The names the embedded default tries, in registry order.
std::vector<std::string> DefaultMethodNames();

// "oracle-resim:bullet" -> "oracle-resim_bullet": letters, digits, '.', '-', '_' kept.
std::string MethodSlug(const std::string& name);

}  // namespace ft::benchmarks
