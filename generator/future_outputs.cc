#include "generator/future_outputs.h"

#include "core/npy.h"
#include "dataset/layout.h"
#include "render/depth_flow.h"
#include "render/rollout_renderer.h"

namespace ft::generator {
namespace fs = std::filesystem;

OrderedJson EventsJson(const std::vector<sim::CollisionEvent>& events,
                       const render::Camera& camera) {
  OrderedJson collisions = OrderedJson::array();
  for (const sim::CollisionEvent& e : events) {
    const render::Projection p = camera.Project(e.position);
    const OrderedJson image_position =
        p.depth > 0.0 ? OrderedJson{p.pixel.x(), p.pixel.y()} : OrderedJson(nullptr);
    collisions.push_back({{"frame", e.frame},
                          {"time", e.time},
                          {"instances", {e.instances[0], e.instances[1]}},
                          {"position", {e.position.x(), e.position.y(), e.position.z()}},
                          {"image_position", image_position},
                          {"normal", {e.normal.x(), e.normal.y(), e.normal.z()}},
                          {"impulse", e.impulse}});
  }
  return {{"collisions", collisions}};
}

void WriteFutureOutputs(const fs::path& dir, int future, const Outputs& outputs,
                        const render::RolloutRenderer& renderer,
                        const scenes::Trajectory& trajectory,
                        const render::RenderedRollout& rendered,
                        const std::vector<sim::CollisionEvent>& events,
                        render::DepthFlow* scratch) {
  if (!outputs.depth && !outputs.flow && !outputs.events) return;
  const render::Camera& camera = renderer.camera();
  fs::create_directories(dir / dataset::FutureFramesDir(future));
  if (outputs.depth || outputs.flow) {
    std::vector<render::LabelView> labels;
    labels.reserve(rendered.frames.size());
    for (const render::Frame& frame : rendered.frames) labels.push_back(frame.labels());
    render::DepthFlow& arrays = *scratch;
    render::ComputeDepthFlow(camera, renderer.scene(), renderer.meshes(), trajectory, labels,
                             outputs.depth, outputs.flow, &arrays);
    const std::int64_t t = trajectory.frames(), h = camera.height(), w = camera.width();
    if (outputs.depth) {
      WriteNpy(dir / dataset::FutureDepthPath(future), DType::kFloat32, {t, h, w},
               arrays.depth.data());
    }
    if (outputs.flow) {
      WriteNpy(dir / dataset::FutureForwardFlowPath(future), DType::kFloat32, {t, h, w, 2},
               arrays.forward_flow.data());
      WriteNpy(dir / dataset::FutureBackwardFlowPath(future), DType::kFloat32, {t, h, w, 2},
               arrays.backward_flow.data());
    }
  }
  if (outputs.events) {
    WriteJsonFile(dir / dataset::FutureEventsPath(future), EventsJson(events, camera));
  }
}

}  // namespace ft::generator
