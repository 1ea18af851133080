#pragma once
// The provenance a benchmark run records (leaderboard.json "versions"): this build's version
// and git commit, every compiled-in engine's version, Eigen and nlohmann_json, and what the
// dataset's manifest says made the data (generator, renderer per split).
#include "core/json_io.h"
#include "dataset/manifest.h"

namespace ft::benchmarks {

OrderedJson RunVersions(const dataset::Manifest& data);

}  // namespace ft::benchmarks
