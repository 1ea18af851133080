#pragma once
// Per-pixel depth and exact optical flow from a frame's label buffers (docs/format.md,
// frames/fFFF/depth.npy and forward_flow.npy / backward_flow.npy).
//
// Both are defined at pixel centres (i + 0.5, j + 0.5), from the label pass of the frame
// (render::Renderer::RenderLabels: the instance id there) and exact ray casts:
// - depth: the distance (m) from the camera centre to the surface point along the pixel's
//   ray, as Kubric's MOVi datasets define depth (not the camera z); +inf where the ray hits
//   nothing. A pixel of object k takes the pixel-centre ray cast in double precision against
//   object k alone (SceneRayCaster::CastObject: the analytic sphere or cylinder, the cube's or
//   mesh's triangles); floor pixels the ray/plane z = 0 intersection. Where the label pass and
//   the cast disagree about a silhouette pixel (float rounding on the GPU), the pixel keeps
//   the label pass's camera z times the length of the ray's direction.
// - flow from frame `from` to frame `to`: that surface point is taken into its object's local
//   frame with the object's pose at `from`, moved with its pose at `to` and projected; the flow
//   is that image position minus the pixel centre, (dx, dy) px. Floor and background pixels
//   have zero flow (the camera is static); a point that lands at or behind the camera centre
//   has NaN flow.
#include <cstdint>
#include <vector>

#include "render/camera.h"
#include "render/mesh.h"
#include "render/ray_cast.h"
#include "scenes/scene_spec.h"
#include "scenes/trajectory.h"

namespace ft::render {

// The label buffers of one frame (render::Renderer::RenderLabels), width * height each,
// row-major from the top row. Non-owning.
struct LabelView {
  const std::uint8_t* ids = nullptr;
  const float* depth = nullptr;
};

// The per-pixel rays of a camera, the same for every frame: pixel p = j * W + i's centre
// direction d = ((i + 0.5 - cx) / fx, (j + 0.5 - cy) / fy, 1) in the camera frame (its multiple
// by the camera z is the surface point), |d| and the unit world direction R d / |d|.
struct PixelRays {
  std::vector<Eigen::Vector3d> camera;
  std::vector<double> norm;
  std::vector<Eigen::Vector3d> world;
  // the camera they were made for (Make() redoes them only for another one)
  std::vector<double> key;

  void Make(const Camera& camera);
};

// Exact distance depth of one frame (see above): out[j * W + i] (m, double), W * H values,
// +inf where nothing is hit. `caster` holds the frame's scene at its poses, `rays` are the
// camera's (PixelRays::Make). Throws ft::InputError if the label view lacks its buffers or an
// id names no object of the caster.
void DistanceDepth(const Camera& camera, const PixelRays& rays, const SceneRayCaster& caster,
                   const LabelView& labels, double* out);

// Flow of the pixels of frame `from` to frame `to` of `trajectory`, whose label buffers
// `labels` and distance depth `distance` (DistanceDepth) are: out[(j * W + i) * 2 + {0, 1}] =
// (dx, dy) px. from == to gives zeros. Throws ft::InputError if a frame index is out of range,
// the buffers are missing, or an id names no object of the trajectory.
void SurfaceFlow(const Camera& camera, const PixelRays& rays, const scenes::Trajectory& trajectory,
                 int from, int to, const LabelView& labels, const double* distance, float* out);

// The per-future arrays: depth [T, H, W], forward and backward flow [T, H, W, 2], the
// forward flow at t mapping frame t to t + 1 (zeros at T - 1), the backward flow at t mapping
// t to t - 1 (zeros at frame 0). `labels[t]` are frame t's buffers. An array is left empty
// when not asked for. A DepthFlow may be reused: its memory is kept.
// `scene` and `meshes` (its mesh shapes registered) are what the frames were rendered from.
struct DepthFlow {
  std::vector<float> depth;
  std::vector<float> forward_flow;
  std::vector<float> backward_flow;
  std::vector<double> distance;  // scratch: one frame's exact distances
  PixelRays rays;                // scratch: the camera's pixel rays
};
void ComputeDepthFlow(const Camera& camera, const scenes::SceneSpec& scene,
                      const MeshLibrary& meshes, const scenes::Trajectory& trajectory,
                      const std::vector<LabelView>& labels, bool depth, bool flow, DepthFlow* out);

}  // namespace ft::render
