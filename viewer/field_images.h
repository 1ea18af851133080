#pragma once
// The pictures of a future's depth and flow for the viewer (docs/generator.md, "The viewer"):
// its T frames stacked top to bottom in one PNG of W x (T H) pixels, frame t in rows
// [t H, (t + 1) H), so that a page opened from file:// shows any frame through an <img>.
#include "core/npy.h"
#include "core/png.h"

namespace ft::viewer {

// A stacked picture and the values its colour scale spans.
struct FieldImage {
  Image8 image;
  double lo = 0;  // depth: the nearest finite depth (m); flow: 0
  double hi = 0;  // depth: the farthest finite depth (m); flow: the saturating magnitude (px)
};

// depth.npy, float32 [T, H, W] (m): grey, linear in inverse depth from 255 at `lo` to 32 at
// `hi`; 0 where the depth is not finite (nothing hit).
FieldImage DepthImage(const NpyArray& depth);

// forward_flow.npy, float32 [T, H, W, 2] ((dx, dy) px): RGB, the previews' colours
// (generator/flow_colours.h) saturating at the largest magnitude of the whole future.
FieldImage FlowImage(const NpyArray& flow);

}  // namespace ft::viewer
