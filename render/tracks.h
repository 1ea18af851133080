#pragma once
// Exact point tracks and their visibility (docs/format.md: query grid, pixel centres, frame 0).
//
// 1. The query grid: Gy x Gx points, point (gx, gy) at the centre of its s x s cell,
//    ((gx + 0.5) s_x, (gy + 0.5) s_y) with s_x = width / Gx, s_y = height / Gy (px; 4, 12, ...,
//    252 for the default 32 x 32 grid at 256 x 256).
// 2. CastQueryPoints(): at frame 0 a ray through each continuous grid position is cast exactly
//    (double precision, render/ray_cast.h) against the surfaces the renderer draws, posed by
//    the frame-0 poses: the analytic spheres and cylinders the physics simulates (so a tracked
//    sphere point lies on the sphere to rounding), the triangles of cubes and meshes, and the
//    floor plane z = 0. The surface point and its normal are kept in the hit object's local
//    frame; floor points are static in the world.
// 3. ComputeTracks(): every frame, each point is moved with its object's pose and projected
//    with the camera; it is visible when it is within the clip range (near < depth < far),
//    inside the image, and the first surface along the ray through the centre of its pixel
//    (floor(x), floor(y)), cast exactly against the frame's posed surfaces as in 2, is its
//    own object (the floor for a floor point) at a camera depth within `depth_tolerance`
//    (relative) of its own surface's. The pixel centre lies up to 0.7 px from the point; on a
//    floor seen at a grazing angle that offset alone changes the depth by more than 1%. So the
//    cast depth is compared with the depth at the pixel centre of the plane through the point
//    with its surface normal (exact for flat faces and the floor, second-order close on
//    spheres and cylinders), not with the point's own depth. The label pass draws the same
//    surfaces at the same pixel centres (render/ray_cast.h), so visibility agrees with the
//    masks up to the GPU's float rounding on silhouettes, and needs no rendering.
// A ray that hits nothing (possible only for a camera that sees the sky) gives a point that
// stays at its grid position and is never visible; its query object is 0.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/query_grid.h"
#include "render/camera.h"
#include "render/mesh.h"
#include "render/pose.h"
#include "scenes/scene_spec.h"
#include "scenes/trajectory.h"

namespace ft::render {

struct TrackOptions {
  int grid_x = 32;                // Gx, must divide the image width
  int grid_y = 32;                // Gy, must divide the image height
  double depth_tolerance = 0.01;  // relative depth agreement for visibility
};

// Throws ft::InputError ("render::ValidateTracks(): ...") unless the grid is positive and
// divides the resolution (width x height px), the resolution is within 1..kMaxResolution,
// the depth tolerance is in (0, 1) and frames >= 2.
void ValidateTracks(const TrackOptions& options, int width, int height, int frames);

// The query grid of `options` on a width x height px frame (core/query_grid.h).
QueryGrid GridOf(const TrackOptions& options, int width, int height);
// The continuous image position (px) of query point (gx, gy) of that grid.
Eigen::Vector2d QueryPosition(const TrackOptions& options, int width, int height, int gx, int gy);

// The frame-0 surface points of the grid, row-major [gy][gx].
struct QueryPoints {
  int grid_x = 0;
  int grid_y = 0;
  std::vector<int> object;              // kNoHit, kFloorId (0) or the 1-based object id
  std::vector<Eigen::Vector3d> local;   // object-local (m, world = R * local + p); floor: world
  std::vector<Eigen::Vector3d> normal;  // the surface's unit normal there, same frame as local

  // Object id under each query, uint8 [Gy][Gx] (0 = floor or nothing), as query_objects.npy.
  std::vector<std::uint8_t> QueryObjects() const;
};

// Casts the query rays against `scene`'s meshes at `poses` (frame 0). Throws ft::InputError
// on a grid that does not divide the camera's resolution or a pose count mismatch.
QueryPoints CastQueryPoints(const Camera& camera, const scenes::SceneSpec& scene,
                            const MeshLibrary& meshes, const std::vector<Pose>& poses,
                            const TrackOptions& options);

// Tracks of one future, as tracks.npy / visible.npy / query_objects.npy hold them.
struct Tracks {
  int frames = 0;
  int grid_y = 0;
  int grid_x = 0;
  std::vector<float> xy;                    // float32 [T][Gy][Gx][2]: (x, y) px
  std::vector<std::uint8_t> visible;        // uint8 [T][Gy][Gx]: 1 visible, 0 occluded/out
  std::vector<std::uint8_t> query_objects;  // uint8 [Gy][Gx]
};

// Moves `points` with `trajectory` (frame t uses its poses at t), projects them with `camera`
// and decides their visibility by ray casts against `scene`'s surfaces (drawn with `meshes`)
// posed at each frame. Points behind the camera get (x, y) = (0, 0) and are not visible.
// Throws ft::InputError on inconsistent sizes, T < 2, or a grid that does not divide the
// resolution.
Tracks ComputeTracks(const Camera& camera, const scenes::SceneSpec& scene,
                     const MeshLibrary& meshes, const QueryPoints& points,
                     const scenes::Trajectory& trajectory, const TrackOptions& options);

}  // namespace ft::render
