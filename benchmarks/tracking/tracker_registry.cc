#include "benchmarks/tracking/tracker_registry.h"

#include <algorithm>

#include "benchmarks/methods/method_registry.h"
#include "benchmarks/tracking/flow_tracker.h"
#include "benchmarks/tracking/static_tracker.h"
#include "core/error.h"

namespace ft::benchmarks {

const Registry<std::function<ResolvedTracker()>>& Trackers() {
  // the one list: {name, description, factory}; sorted by the Registry
  static const Registry<std::function<ResolvedTracker()>> registry(
      "tracker", {{"dis-flow", FlowTrackerEntry().description, FlowTrackerEntry},
                  {"static", StaticTrackerEntry().description, StaticTrackerEntry}});
  return registry;
}

std::vector<std::string> ParseTrackerList(const std::string& text) {
  std::vector<std::string> names;
  if (text == "none") return names;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    names.push_back(text.substr(start, comma - start));
    if (names.back().empty()) {
      throw InputError("--trackers: expected comma-separated tracker names or none, got '" + text +
                       "' (valid: " + Trackers().NamesJoined() + ")");
    }
    start = comma + 1;
  }
  return names;
}

std::vector<ResolvedTracker> ResolveTrackers(const std::vector<std::string>& builtin,
                                             const std::vector<std::string>& method_specs) {
  std::vector<ResolvedTracker> trackers;
  for (const std::string& name : builtin) {
    if (std::count(builtin.begin(), builtin.end(), name) > 1) {
      throw InputError("--trackers: '" + name + "' is listed twice");
    }
    try {
      trackers.push_back(Trackers().Find(name).factory());
    } catch (const InputError& e) {
      throw InputError(std::string("--trackers: ") + e.what());
    }
  }
  for (ResolvedTracker& t : TrackersOfMethods(method_specs)) trackers.push_back(std::move(t));
  return trackers;
}

}  // namespace ft::benchmarks
