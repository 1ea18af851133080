#pragma once
// The closed list of forecasters the benchmark can run (docs/benchmark.md), in one place
// (method_registry.cc). A method is named on the command line by a spec:
//   static | nearest-neighbour | oracle-resim:bullet | oracle-resim:ode
//   | external:<name>=<dir>
//   | forecaster | forecaster-2f | regression | raw-flow  (builds with LibTorch)
// Resolving a spec does the one-time work (load a training index, check a folder or a
// checkpoint) and returns a ResolvedMethod: what the leaderboard reports of the method and the
// hooks the runner calls, each filled in by the method's own file. The runner treats every
// method alike through them.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "benchmarks/methods/forecast_method.h"
#include "benchmarks/tracking/point_tracker.h"
#include "core/json_io.h"
#include "core/registry.h"
#include "dataset/data_identity.h"

namespace ft::benchmarks {

// What resolving a method may need from the run.
struct MethodContext {
  std::filesystem::path data;         // dataset root (holds dataset.json)
  std::string train_split = "train";  // for methods that learn or retrieve from data
  std::filesystem::path checkpoints;  // LibTorch methods: <checkpoints>/<method>; empty:
                                      // the shipped checkpoints (model::ShippedCheckpoint)
};

// What a method is: where its rows go in the embedded default's order, and whether it may read
// the true scene.
enum class MethodRole {
  kBaseline,    // a reference any forecaster should beat (static, nearest-neighbour)
  kForecaster,  // a forecaster: learned, or a user's predictions
  kTracker,     // a point tracker's tracks of the true futures (tracked-gt), not a forecast
  kPrivileged,  // reads the true scene (an oracle): the floor, not a real forecaster
};

// What a method reads of a scene besides frame 0, the camera and the query grid. A method is
// not run on a split that lacks one of them (method_availability.h).
struct MethodInputs {
  bool frame1 = false;  // frame 1 of the first true future (data kept with --frames all)
  bool scene = false;   // the true scene description: set for MethodRole::kPrivileged alone
};

// A method ready to run.
struct ResolvedMethod {
  std::string spec;  // as given: "external:mine=/preds"
  std::string name;  // as reported: "external:mine"
  std::string slug;  // file-name safe: "external_mine"
  std::string description;
  MethodInputs inputs;

  // Makes a fresh forecaster; called once per worker thread.
  std::function<std::unique_ptr<ForecastMethod>()> make;
  // What the method's output for one scene depends on beyond the data and the run's settings
  // (a predictions file's stamp, a checkpoint's identity, a retrieval split): fields added to
  // that scene's cache key (prediction_cache.h). Default: none.
  std::function<OrderedJson(const ForecastInput&)> cache_key_fields = [](const ForecastInput&) {
    return OrderedJson::object();
  };
  // Checks what the method will read for one scene, before any work starts (external
  // predictions: every file in full); throws ft::InputError. Default: nothing to check.
  std::function<void(const ForecastInput&)> check_input = [](const ForecastInput&) {};
  // Whether the method samples the true distribution of futures of data simulated with
  // `engine`: the ground-truth floor (oracle-resim on the data's own engine). Default: no.
  std::function<bool(const std::string& engine)> is_floor = [](const std::string&) {
    return false;
  };

  // What a learned method was trained on (its checkpoint's record); none for the others.
  std::optional<dataset::DataIdentity> trained_on;

  // Whether the method reads the true scene (an oracle, not a real forecaster).
  bool privileged() const { return inputs.scene; }
};

// One registry entry: how to resolve a spec of this kind.
struct MethodFactory {
  // the spec's prefix of an entry whose spec carries an argument ("external:" of
  // external:<name>=<dir>: the spec is prefix + argument); nullptr: the spec is the name
  const char* prefix = nullptr;
  MethodRole role = MethodRole::kForecaster;  // ResolveMethod sets inputs.scene from it
  // the place of its rows in the embedded default's list (lower first; ties in registry order):
  // the baselines, the learned methods, then the privileged references
  int rank = 0;
  // tried by the embedded default (needs no argument): it runs where it resolves, on the
  // splits that have what it reads (method_availability.h), and is listed as not run elsewhere
  bool in_default = false;
  std::function<ResolvedMethod(const std::string& argument, const MethodContext& context)> resolve;
  // An entry of role kTracker names a point tracker too: the spec's tracker, scored in the
  // point-tracking table beside the method's tracked-gt rows (external-tracker:<name>=<dir>).
  // Empty for every other entry.
  std::function<ResolvedTracker(const std::string& argument)> tracker;
};

// Every method compiled into this build, sorted by name. The external entry is listed as
// "external:<name>=<dir>".
const Registry<MethodFactory>& Methods();

// Resolves a spec (an entry's name, or its prefix and an argument); throws ft::InputError
// listing the valid names for an unknown one, and for a malformed argument or a missing
// resource (training split, folder, checkpoint).
ResolvedMethod ResolveMethod(const std::string& spec, const MethodContext& context);

// The point trackers that method specs name (the entries with a `tracker`), in spec order; a
// spec of any other entry names none. ft::InputError for a malformed argument or folder.
std::vector<ResolvedTracker> TrackersOfMethods(const std::vector<std::string>& specs);

// The names the embedded default tries, by rank (MethodFactory::rank), ties in registry order.
std::vector<std::string> DefaultMethodNames();

// "oracle-resim:bullet" -> "oracle-resim_bullet": letters, digits, '.', '-', '_' kept.
std::string MethodSlug(const std::string& name);

// A method called `name` (spec = name, slug from it), for the resolvers to fill in.
ResolvedMethod NamedMethod(const std::string& name);

}  // namespace ft::benchmarks
