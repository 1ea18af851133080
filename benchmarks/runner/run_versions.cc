#include "benchmarks/runner/run_versions.h"

#include <Eigen/Core>
#include <string>

#include "core/version.h"
#include "sim/engine_registry.h"

namespace ft::benchmarks {

OrderedJson RunVersions(const dataset::Manifest& data) {
  OrderedJson v;
  v["futuretracks"] = kVersion;
  v["git_commit"] = kGitCommit;
  OrderedJson engines = OrderedJson::object();
  for (const auto& e : sim::Engines().entries()) engines[e.name] = e.factory()->version();
  v["engines"] = engines;
  v["eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
               "." + std::to_string(EIGEN_MINOR_VERSION);
  v["nlohmann_json"] = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                       std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                       std::to_string(NLOHMANN_JSON_VERSION_PATCH);
  v["dataset_generator"] = data.generator();
  OrderedJson renderers = OrderedJson::object();
  for (const std::string& name : data.SplitNames()) renderers[name] = data.Split(name).renderer;
  v["dataset_renderer"] = renderers;
  return v;
}

}  // namespace ft::benchmarks
