#include "generator/outputs.h"

#include "core/error.h"

namespace ft::generator {

std::vector<std::string> OutputNames(const Outputs& o) {
  std::vector<std::string> names;
  if (o.rgb) names.push_back("rgb");
  if (o.mask) names.push_back("mask");
  if (o.depth) names.push_back("depth");
  if (o.flow) names.push_back("flow");
  if (o.events) names.push_back("events");
  return names;
}

Outputs ParseOutputs(const std::string& list) {
  Outputs o;
  o.rgb = o.mask = false;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t end = std::min(list.find(',', begin), list.size());
    const std::string name = list.substr(begin, end - begin);
    if (name == "rgb") {
      o.rgb = true;
    } else if (name == "mask") {
      o.mask = true;
    } else if (name == "depth") {
      o.depth = true;
    } else if (name == "flow") {
      o.flow = true;
    } else if (name == "events") {
      o.events = true;
    } else if (name == "all") {
      o = Outputs{true, true, true, true, true};
    } else {
      throw InputError(
          "--outputs: expected a comma-separated list of rgb, mask, depth, flow, "
          "events or all, got '" +
          name + "' in '" + list + "'");
    }
    begin = end + 1;
  }
  return o;
}

}  // namespace ft::generator
