#pragma once
// Which per-future outputs `generate-dataset --outputs LIST` writes (docs/format.md):
// rgb and mask (the kept frames' PNGs, the default), depth, flow and events.
#include <string>
#include <vector>

namespace ft::generator {

struct Outputs {
  bool rgb = true;      // frames/fFFF/rgb_TTTTT.png (with frames "all")
  bool mask = true;     // frames/fFFF/mask_TTTTT.png (with frames "all")
  bool depth = false;   // frames/fFFF/depth.npy
  bool flow = false;    // frames/fFFF/forward_flow.npy, backward_flow.npy
  bool events = false;  // frames/fFFF/events.json

  bool operator==(const Outputs& o) const {
    return rgb == o.rgb && mask == o.mask && depth == o.depth && flow == o.flow &&
           events == o.events;
  }
  bool operator!=(const Outputs& o) const { return !(*this == o); }
  // Whether this is the default list, rgb,mask.
  bool IsDefault() const { return *this == Outputs{}; }
};

// The names of the selected outputs in their fixed order (rgb, mask, depth, flow, events).
std::vector<std::string> OutputNames(const Outputs& outputs);

// Parses a comma-separated list of rgb, mask, depth, flow, events and all (every output),
// e.g. "rgb,mask,depth". Throws ft::InputError naming --outputs on an empty list, an empty or
// unknown name.
Outputs ParseOutputs(const std::string& list);

}  // namespace ft::generator
