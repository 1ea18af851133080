#include "benchmarks/forecaster_registry.h"

#include <algorithm>
#include <cctype>

#include "benchmarks/external_predictions.h"
#include "benchmarks/external_tracker.h"
#include "benchmarks/nearest_neighbour.h"
#include "benchmarks/oracle_resim.h"
#include "benchmarks/static_forecaster.h"
#include "core/config.h"
#include "core/error.h"
#if FT_WITH_TORCH
#include "benchmarks/model_forecaster.h"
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
    {kExternalName, "predictions read from <dir>/<split>/<scene>/tracks.npy", ExternalMethod()},
    {kExternalTrackerName, "tracked-gt:<name>: a tracker's tracks of the true futures, read from "
     "<dir>/<split>/<scene>/f<NNN>/", ExternalTrackerMethod()},
    {"nearest-neighbour", "retrieves training scenes by frame-0 similarity, transfers their motion",
     NearestNeighbourMethod()},
#if FT_WITH_BULLET
    {"oracle-resim:bullet", "privileged: re-simulates the true initial state with Bullet",
     OracleMethod("bullet")},
#endif
#if FT_WITH_ODE
    {"oracle-resim:ode", "privileged: re-simulates the true initial state with ODE",
     OracleMethod("ode")},
#endif
    {"static", "every point stays at its query position", StaticMethod()},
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

ResolvedMethod ResolveMethod(const std::string& spec, const MethodContext& context) {
  const Registry<MethodFactory>& methods = Methods();
  // the entry: the one whose prefix starts the spec (<prefix><argument>), else by name
  const auto with_prefix =
      std::find_if(methods.entries().begin(), methods.entries().end(), [&](const auto& e) {
        return e.factory.prefix != nullptr && spec.rfind(e.factory.prefix, 0) == 0;
      });
  const bool prefixed = with_prefix != methods.entries().end();
  const auto* entry = prefixed ? &*with_prefix : &methods.Find(spec);
  const std::string argument =
      prefixed ? spec.substr(std::string(entry->factory.prefix).size()) : std::string();
  ResolvedMethod m = entry->factory.resolve(argument, context);
  m.description = entry->description;
  m.inputs.scene = entry->factory.role == MethodRole::kPrivileged;
  return m;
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
