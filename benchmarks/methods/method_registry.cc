#include "benchmarks/methods/method_registry.h"

#include <algorithm>
#include <cctype>

#include "benchmarks/external/external_predictions.h"
#include "benchmarks/external/external_tracker.h"
#include "benchmarks/methods/nearest_neighbour.h"
#include "benchmarks/methods/oracle_resim.h"
#include "benchmarks/methods/static_method.h"
#include "core/config.h"
#include "core/error.h"
#if FT_WITH_TORCH
#include "benchmarks/methods/track_model_method.h"
#endif

namespace ft::benchmarks {

namespace {

constexpr const char* kExternalName = "external:<name>=<dir>";
constexpr const char* kExternalTrackerName = "external-tracker:<name>=<dir>";

}  // namespace

std::string MethodSlug(const std::string& name) {
  std::string slug = name;
  for (char& c : slug) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (!std::isalnum(u) && c != '.' && c != '-' && c != '_') c = '_';
  }
  return slug;
}

ResolvedMethod NamedMethod(const std::string& name) {
  ResolvedMethod m;
  m.spec = name;
  m.name = name;
  m.slug = MethodSlug(name);
  return m;
}

const Registry<MethodFactory>& Methods() {
  // the one list: {name, description, factory}; sorted by the Registry
  // clang-format off
  static const Registry<MethodFactory> registry("forecaster", {
    {kExternalName, "predictions read from <dir>/<split>/<scene>/tracks.npy", ExternalEntry()},
    {kExternalTrackerName, "tracked-gt:<name>: a tracker's tracks of the true futures, read from "
     "<dir>/<split>/<scene>/f<NNN>/", ExternalTrackerEntry()},
    {"nearest-neighbour", "retrieves training scenes by frame-0 similarity, transfers their motion",
     NearestNeighbourEntry()},
#if FT_WITH_BULLET
    {"oracle-resim:bullet", "privileged: re-simulates the true initial state with Bullet",
     OracleMethod("bullet")},
#endif
#if FT_WITH_ODE
    {"oracle-resim:ode", "privileged: re-simulates the true initial state with ODE",
     OracleMethod("ode")},
#endif
    {"static", "every point stays at its query position", StaticEntry()},
#if FT_WITH_TORCH
    {"forecaster", "the built-in latent flow-matching forecaster", ModelMethod("forecaster")},
    {"forecaster-2f", "the built-in forecaster conditioned on frames 0 and 1 (data kept with "
     "--frames all)", ModelMethod("forecaster-2f")},
    {"raw-flow", "flow matching on raw track coordinates, no VAE", ModelMethod("raw-flow")},
    {"regression", "deterministic network trained with MSE (the mean)", ModelMethod("regression")},
#endif
  });
  // clang-format on
  return registry;
}

namespace {

// The entry whose prefix starts `spec` (<prefix><argument>), with the argument; nullptr when
// none does.
const Registry<MethodFactory>::Entry* PrefixedEntry(const std::string& spec,
                                                    std::string* argument) {
  for (const auto& e : Methods().entries()) {
    if (e.factory.prefix != nullptr && spec.rfind(e.factory.prefix, 0) == 0) {
      *argument = spec.substr(std::string(e.factory.prefix).size());
      return &e;
    }
  }
  return nullptr;
}

}  // namespace

ResolvedMethod ResolveMethod(const std::string& spec, const MethodContext& context) {
  // the entry: the one whose prefix starts the spec, else by name
  std::string argument;
  const auto* entry = PrefixedEntry(spec, &argument);
  if (entry == nullptr) entry = &Methods().Find(spec);
  ResolvedMethod m = entry->factory.resolve(argument, context);
  m.description = entry->description;
  m.inputs.scene = entry->factory.role == MethodRole::kPrivileged;
  return m;
}

std::vector<ResolvedTracker> TrackersOfMethods(const std::vector<std::string>& specs) {
  std::vector<ResolvedTracker> trackers;
  for (const std::string& spec : specs) {
    std::string argument;
    const auto* entry = PrefixedEntry(spec, &argument);
    if (entry != nullptr && entry->factory.tracker)
      trackers.push_back(entry->factory.tracker(argument));
  }
  return trackers;
}

std::vector<std::string> DefaultMethodNames() {
  std::vector<const Registry<MethodFactory>::Entry*> entries;
  for (const auto& e : Methods().entries()) {
    if (e.factory.in_default) entries.push_back(&e);
  }
  std::stable_sort(entries.begin(), entries.end(),
                   [](const auto* a, const auto* b) { return a->factory.rank < b->factory.rank; });
  std::vector<std::string> names;
  for (const auto* e : entries) names.push_back(e->name);
  return names;
}

}  // namespace ft::benchmarks
