#pragma once
// Drawing helpers of the previews (preview/preview.h) for the optional outputs: optical flow
// as colour, and collision events as marks.
#include <opencv2/core.hpp>

#include "core/json_io.h"
#include "generator/flow_colours.h"

namespace ft::preview {

// One frame of flow (float32 [H, W, 2], (dx, dy) px) as a BGR image: hue is the direction,
// saturation the magnitude relative to `max_magnitude` (px; saturated above), white where the
// flow is zero, black where it is not finite.
cv::Mat FlowToBgr(const float* flow, int width, int height, double max_magnitude);

// Marks the collisions of `events` (events.json) that happened at frame `frame` or the two
// frames before it: a ring at each event's image position (times `scale`), fading with age.
void MarkCollisions(const OrderedJson& events, int frame, double scale, cv::Mat* image);

}  // namespace ft::preview
