#pragma once
// The closed list of built-in point trackers of the point-tracking table (docs/tapvid.md), in
// one place (tracker_registry.cc), plus the external trackers named among the methods:
//   static | dis-flow | external-tracker:<name>=<dir> (given with --methods)
#include <functional>
#include <string>
#include <vector>

#include "benchmarks/tracking/point_tracker.h"
#include "core/registry.h"

namespace ft::benchmarks {

// The built-in trackers, sorted by name.
const Registry<std::function<ResolvedTracker()>>& Trackers();

// --trackers: "a,b" -> {a, b}; "none" -> {}.
std::vector<std::string> ParseTrackerList(const std::string& text);

// The trackers of a run: the built-in ones named in `builtin` (--trackers, each once, in that
// order), then the trackers the method specs name (TrackersOfMethods, method_registry.h).
// ft::InputError for an unknown or repeated name, a malformed spec or a missing folder.
std::vector<ResolvedTracker> ResolveTrackers(const std::vector<std::string>& builtin,
                                             const std::vector<std::string>& method_specs);

}  // namespace ft::benchmarks
