#pragma once
// Optical flow as colour, as the previews (preview_overlays.h) and the viewer draw it: hue is
// the direction, saturation the magnitude relative to a maximum (saturated above), white where
// the flow is zero, black where it is not finite. Free of OpenCV's headers.
#include <cstddef>

#include "core/png.h"

namespace ft::generator {

// One frame of flow (float32 [H, W, 2], (dx, dy) px) as an 8-bit RGB image, the colours of
// the previews (FlowToBgr, preview_overlays.h) with `max_magnitude` (px) fully saturated.
Image8 FlowToRgb(const float* flow, int width, int height, double max_magnitude);

// The largest finite flow magnitude (px) over `count` (dx, dy) pairs, at least 1.
double MaxFlowMagnitude(const float* flow, std::size_t count);

}  // namespace ft::generator
