#include "benchmarks/forecaster_registry.h"

#include <cctype>

#include "benchmarks/external_predictions.h"
#include "benchmarks/nearest_neighbour.h"
#include "benchmarks/oracle_resim.h"
#include "benchmarks/static_forecaster.h"
#include "core/error.h"
#include "sim/engine_registry.h"
#if FT_WITH_TORCH
#include "benchmarks/model_forecaster.h"
#endif

namespace ft::benchmarks {

namespace {

constexpr const char* kExternalName = "external:<name>=<dir>";
constexpr const char* kExternalPrefix = "external:";

ResolvedMethod Basic(const std::string& name, const Registry<MethodFactory>::Entry* entry) {
  ResolvedMethod m;
  m.spec = name;
  m.name = name;
  m.slug = MethodSlug(name);
  if (entry != nullptr) m.description = entry->description;
  return m;
}

MethodFactory StaticMethod() {
  MethodFactory f;
  f.in_default = true;
  f.resolve = [](const std::string&, const MethodContext&) {
    ResolvedMethod m = Basic("static", nullptr);
    m.make = [] { return std::make_unique<StaticForecaster>(); };
    return m;
  };
  return f;
}

MethodFactory NearestNeighbourMethod() {
  MethodFactory f;
  f.in_default = true;
  f.resolve = [](const std::string&, const MethodContext& context) {
    ResolvedMethod m = Basic("nearest-neighbour", nullptr);
    std::shared_ptr<const TrainIndex> index = LoadTrainIndex(context.data, context.train_split);
    m.make = [index] { return std::make_unique<NearestNeighbourForecaster>(index); };
    return m;
  };
  return f;
}

MethodFactory OracleMethod(const std::string& engine) {
  MethodFactory f;
  f.in_default = true;
  f.resolve = [engine](const std::string&, const MethodContext&) {
    ResolvedMethod m = Basic("oracle-resim:" + engine, nullptr);
    m.privileged = true;
    m.engine = engine;
    sim::MakeEngine(engine);  // fails here, not on a worker, if it is not compiled in
    m.make = [engine] { return std::make_unique<OracleResimForecaster>(engine); };
    return m;
  };
  return f;
}

MethodFactory ExternalMethod() {
  MethodFactory f;
  f.takes_argument = true;
  f.resolve = [](const std::string& argument, const MethodContext&) {
    // <name>=<dir>
    const std::size_t eq = argument.find('=');
    const std::string name = eq == std::string::npos ? "" : argument.substr(0, eq);
    const std::string dir = eq == std::string::npos ? "" : argument.substr(eq + 1);
    const bool name_ok = !name.empty() && name.size() <= 64 &&
                         name.find_first_not_of(
                             "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") ==
                             std::string::npos;
    if (!name_ok || dir.empty()) {
      throw InputError("method 'external:" + argument +
                       "': expected external:<name>=<dir>, <name> of letters, digits, '.', '-' "
                       "or '_' (e.g. external:mine=preds/)");
    }
    ResolvedMethod m = Basic("external:" + name, nullptr);
    m.spec = std::string(kExternalPrefix) + argument;
    m.reads_files = true;
    m.dir = dir;
    ExternalForecaster probe(name, dir);  // the folder must exist
    m.make = [name, dir] { return std::make_unique<ExternalForecaster>(name, dir); };
    return m;
  };
  return f;
}

}  // namespace

std::string MethodSlug(const std::string& name) {
  std::string slug = name;
  for (char& c : slug) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (!std::isalnum(u) && c != '.' && c != '-' && c != '_') c = '_';
  }
  return slug;
}

const Registry<MethodFactory>& Methods() {
  // the one list: {name, description, factory}; sorted by the Registry
  // clang-format off
  static const Registry<MethodFactory> registry("forecaster", {
    {kExternalName, "predictions read from <dir>/<split>/<scene>/tracks.npy", ExternalMethod()},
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
    {"raw-flow", "flow matching on raw track coordinates, no VAE", ModelMethod("raw-flow")},
    {"regression", "deterministic network trained with MSE (the mean)", ModelMethod("regression")},
#endif
  });
  // clang-format on
  return registry;
}

ResolvedMethod ResolveMethod(const std::string& spec, const MethodContext& context) {
  const Registry<MethodFactory>& methods = Methods();
  const bool external = spec.rfind(kExternalPrefix, 0) == 0;
  const auto& entry = methods.Find(external ? kExternalName : spec);
  ResolvedMethod m = entry.factory.resolve(
      external ? spec.substr(std::string(kExternalPrefix).size()) : "", context);
  m.description = entry.description;
  return m;
}

std::vector<std::string> DefaultMethodNames() {
  std::vector<std::string> names;
  for (const auto& e : Methods().entries()) {
    if (e.factory.in_default) names.push_back(e.name);
  }
  return names;
}

}  // namespace ft::benchmarks
