#pragma once
// The optional per-future files of `--outputs` (docs/format.md): frames/fFFF/depth.npy,
// forward_flow.npy, backward_flow.npy and events.json.
#include <filesystem>
#include <vector>

#include "core/json_io.h"
#include "generator/outputs.h"
#include "scenes/trajectory.h"
#include "sim/contact_events.h"

namespace ft::render {
class Camera;
struct RenderedRollout;
class RolloutRenderer;
struct DepthFlow;
}  // namespace ft::render

namespace ft::generator {

// events.json of one future: {"collisions": [...]}, each event's frame, time, instances,
// position, image_position (`camera`'s projection, px; null behind the camera), normal and
// impulse.
OrderedJson EventsJson(const std::vector<sim::CollisionEvent>& events,
                       const render::Camera& camera);

// Writes the depth, flow and events files `outputs` selects for future `future` into the
// scene directory `dir` (frames/fFFF/ is created when needed), from its rendered label
// buffers (of `renderer`'s current scene and camera), its trajectory and its events. `scratch`
// holds the arrays (reused from future to future: large arrays allocated afresh cost more than
// computing them).
void WriteFutureOutputs(const std::filesystem::path& dir, int future, const Outputs& outputs,
                        const render::RolloutRenderer& renderer,
                        const scenes::Trajectory& trajectory,
                        const render::RenderedRollout& rendered,
                        const std::vector<sim::CollisionEvent>& events, render::DepthFlow* scratch);

}  // namespace ft::generator
