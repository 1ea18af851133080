#pragma once
// The per-worker entry point of render/: everything the dataset generator needs to turn a
// scene and its rollouts into frames, instance masks and exact tracks.
//
// Usage, one RolloutRenderer per worker thread (it owns that thread's OSMesa context):
//
//   render::RolloutRenderer renderer(options);          // on the worker thread
//   for (scene ...) {
//     renderer.BeginScene(scene);                        // validates grid/resolution
//     for (future ...) {
//       renderer.RenderRollout(rollout.trajectory,
//                              {render::FrameSet::kAll, render::FrameSet::kAll}, &out);
//       // out.frames[t].rgb, out.frames[t].ids (where rendered), out.tracks
//     }
//   }
//
// RenderRollout() runs the shaded pass for the frames its `rgb` set selects and the label pass
// (ids: the masks; camera z when asked for) for the frames its `labels` set selects; the
// tracks and their visibility come from exact ray casts (render/tracks.h) and need neither.
// Frame 0 is identical for every future of a scene (the same initial placement), so its RGB,
// labels and ray-cast query points are computed once per scene and reused while the next
// trajectory's frame-0 poses are bit-identical. Outputs are deterministic: the same scene and
// trajectory give the same bytes.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/depth_flow.h"
#include "render/mesh.h"
#include "render/osmesa_context.h"
#include "render/renderer.h"
#include "render/tracks.h"
#include "scenes/scene_spec.h"
#include "scenes/trajectory.h"

namespace ft::render {

struct RolloutRendererOptions {
  OsmesaOptions osmesa;
  RenderOptions render;
  MeshDetail mesh;
  TrackOptions tracks;
};

// The frames a pass renders: the shaded RGB picture or the label buffers (ids + depth).
enum class FrameSet {
  kAll,    // every frame (dataset frames "all")
  kFirst,  // frame 0 only (frames "first": image.png, mask.png)
  kNone,   // none (tracks only)
};

// What RenderRollout() renders.
struct RolloutPasses {
  FrameSet rgb = FrameSet::kAll;     // the shaded picture
  FrameSet labels = FrameSet::kAll;  // the label pass: instance ids (masks)
  bool label_depth = true;           // and its camera-z buffer (depth and flow start from it)
};

// One rendered frame. Buffers are height * width (* 3 for rgb), row-major from the top row.
struct Frame {
  std::vector<std::uint8_t> rgb;  // sRGB bytes; empty when not rendered
  std::vector<std::uint8_t> ids;  // instance ids: 0 floor/background, i = scene.objects[i-1];
                                  // empty when the labels were not rendered
  std::vector<float> depth;       // camera z of the surface at each pixel centre (m); 0 = none;
                                  // empty unless the labels were rendered with it

  LabelView labels() const { return {ids.data(), depth.data()}; }
};

// A whole rendered future.
struct RenderedRollout {
  int width = 0;
  int height = 0;
  std::vector<Frame> frames;  // [T]
  Tracks tracks;
};

class RolloutRenderer {
 public:
  // Creates the OSMesa context (current on the calling thread), the meshes and the renderer.
  // Throws ft::Error from OsmesaContext::Create() when OSMesa is unavailable, ft::InputError
  // on bad options.
  explicit RolloutRenderer(const RolloutRendererOptions& options = {});
  ~RolloutRenderer();
  RolloutRenderer(const RolloutRenderer&) = delete;
  RolloutRenderer& operator=(const RolloutRenderer&) = delete;

  // Prepares `scene` (kept by reference until the next BeginScene: it must stay alive).
  // Throws ft::InputError on an invalid camera (resolution over kMaxResolution, ...), a grid
  // that does not divide the resolution, or more than 255 objects.
  void BeginScene(const scenes::SceneSpec& scene);

  // Renders future `trajectory` of the current scene: what `passes` selects of each frame (the
  // other buffers are left empty), and the tracks. `out` is overwritten (its buffers are
  // reused). Throws ft::InputError if T < 2 or the trajectory's object count differs from
  // the scene's.
  void RenderRollout(const scenes::Trajectory& trajectory, const RolloutPasses& passes,
                     RenderedRollout* out);

  // Building blocks, for callers that stream frames themselves.
  // Frame t with RGB and/or labels, these with or without their camera z (what is not asked
  // for is left empty).
  void RenderFrame(const scenes::Trajectory& trajectory, int t, bool rgb, bool labels,
                   bool label_depth, Frame* out);
  // The frame-0 query points of `trajectory` (cached per scene, see the file comment).
  const QueryPoints& FrameZeroQueryPoints(const scenes::Trajectory& trajectory);
  // The tracks of `trajectory` and their visibility (render/tracks.h: no rendering).
  Tracks ComputeTracks(const scenes::Trajectory& trajectory);

  const Camera& camera() const { return renderer_->camera(); }
  // The current scene (requires BeginScene()) and the meshes it is drawn and ray cast with.
  const scenes::SceneSpec& scene() const;
  const MeshLibrary& meshes() const { return *meshes_; }
  const RolloutRendererOptions& options() const { return options_; }
  // "llvmpipe (LLVM ...) / 4.5 (Core Profile) Mesa 22.3.6", for manifests.
  std::string renderer_info() const;

 private:
  void CheckTrajectory(const scenes::Trajectory& trajectory, const char* fn) const;
  // Keeps the frame-0 caches (query points, frame) if `trajectory` starts at the poses they
  // were made for, bit for bit; else drops them and keys them to its frame 0.
  void KeyFrameZeroCache(const scenes::Trajectory& trajectory);

  RolloutRendererOptions options_;
  std::unique_ptr<OsmesaContext> context_;
  std::unique_ptr<MeshLibrary> meshes_;
  std::unique_ptr<Renderer> renderer_;
  const scenes::SceneSpec* scene_ = nullptr;

  // frame-0 cache of the current scene, keyed by the frame-0 pose values
  std::vector<double> frame0_key_;
  std::optional<QueryPoints> frame0_points_;
  std::optional<Frame> frame0_frame_;  // labels always, rgb when rendered
};

}  // namespace ft::render
