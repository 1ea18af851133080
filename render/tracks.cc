#include "render/tracks.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "render/ray_cast.h"

namespace ft::render {

void ValidateTracks(const TrackOptions& options, int width, int height, int frames) {
  const std::string fn = "render::ValidateTracks(): ";
  if (width < 1 || height < 1 || width > kMaxResolution || height > kMaxResolution) {
    throw InputError(fn + "resolution " + std::to_string(width) + "x" + std::to_string(height) +
                     " is outside 1.." + std::to_string(kMaxResolution) + " px");
  }
  GridOf(options, width, height).Check(fn);
  if (!(options.depth_tolerance > 0 && options.depth_tolerance < 1)) {
    throw InputError(fn + "depth tolerance must be in (0, 1), got " +
                     std::to_string(options.depth_tolerance));
  }
  if (frames < 2) {
    throw InputError(fn + "a rollout needs T >= 2 frames, got " + std::to_string(frames));
  }
}

QueryGrid GridOf(const TrackOptions& options, int width, int height) {
  return {width, height, options.grid_x, options.grid_y};
}

Eigen::Vector2d QueryPosition(const TrackOptions& options, int width, int height, int gx, int gy) {
  const QueryGrid grid = GridOf(options, width, height);
  return {grid.X(gx), grid.Y(gy)};
}

std::vector<std::uint8_t> QueryPoints::QueryObjects() const {
  std::vector<std::uint8_t> out(object.size());
  for (std::size_t i = 0; i < object.size(); ++i) {
    out[i] = static_cast<std::uint8_t>(object[i] > 0 ? object[i] : 0);
  }
  return out;
}

QueryPoints CastQueryPoints(const Camera& camera, const scenes::SceneSpec& scene,
                            const MeshLibrary& meshes, const std::vector<Pose>& poses,
                            const TrackOptions& options) {
  ValidateTracks(options, camera.width(), camera.height(), 2);
  const SceneRayCaster caster(scene, meshes, poses);
  QueryPoints points;
  points.grid_x = options.grid_x;
  points.grid_y = options.grid_y;
  const std::size_t n = static_cast<std::size_t>(options.grid_x) * options.grid_y;
  points.object.resize(n);
  points.local.resize(n);
  points.normal.resize(n);
  for (int gy = 0; gy < options.grid_y; ++gy) {
    for (int gx = 0; gx < options.grid_x; ++gx) {
      const std::size_t q = static_cast<std::size_t>(gy) * options.grid_x + gx;
      const Eigen::Vector2d pixel = QueryPosition(options, camera.width(), camera.height(), gx, gy);
      const RayHit hit = caster.Cast(camera.RayThrough(pixel));
      points.object[q] = hit.object;
      // a miss keeps a point far along its ray, so it projects back onto its grid position
      points.local[q] =
          hit.object == kNoHit ? camera.Unproject(pixel, camera.far_clip() * 10) : hit.local_point;
      points.normal[q] = hit.local_normal;
    }
  }
  return points;
}

Tracks ComputeTracks(const Camera& camera, const scenes::SceneSpec& scene,
                     const MeshLibrary& meshes, const QueryPoints& points,
                     const scenes::Trajectory& trajectory, const TrackOptions& options) {
  const std::string fn = "render::ComputeTracks(): ";
  const int w = camera.width(), h = camera.height(), frames = trajectory.frames();
  ValidateTracks(options, w, h, frames);
  if (points.grid_x != options.grid_x || points.grid_y != options.grid_y) {
    throw InputError(fn + "query points were cast for a different grid");
  }
  if (trajectory.objects() != static_cast<int>(scene.objects.size())) {
    throw InputError(fn + "a trajectory of " + std::to_string(trajectory.objects()) +
                     " objects for a scene of " + std::to_string(scene.objects.size()));
  }
  for (std::size_t q = 0; q < points.object.size(); ++q) {
    if (points.object[q] > trajectory.objects()) {
      throw InputError(fn + "query point on object " + std::to_string(points.object[q]) +
                       " of a trajectory with " + std::to_string(trajectory.objects()) +
                       " objects");
    }
  }

  Tracks tracks;
  tracks.frames = frames;
  tracks.grid_y = options.grid_y;
  tracks.grid_x = options.grid_x;
  tracks.query_objects = points.QueryObjects();
  const std::size_t n = points.object.size();
  tracks.xy.resize(static_cast<std::size_t>(frames) * n * 2);
  tracks.visible.assign(static_cast<std::size_t>(frames) * n, 0);

  const Eigen::Matrix3d camera_from_world = camera.world_from_camera().transpose();
  std::vector<Eigen::Matrix3d> rotations(trajectory.objects());
  std::vector<Eigen::Vector3d> positions(trajectory.objects());
  for (int t = 0; t < frames; ++t) {
    const std::vector<Pose> poses = PosesAt(trajectory, t);
    const SceneRayCaster caster(scene, meshes, poses);
    // this frame's poses, as the caster's
    for (int i = 0; i < trajectory.objects(); ++i) {
      rotations[i] = poses[i].rotation.toRotationMatrix();
      positions[i] = poses[i].position;
    }
    float* xy = &tracks.xy[static_cast<std::size_t>(t) * n * 2];
    std::uint8_t* visible = &tracks.visible[static_cast<std::size_t>(t) * n];
    for (std::size_t q = 0; q < n; ++q) {
      // carry the point with its object and project it
      const int object = points.object[q];
      const bool moves = object > 0;
      const Eigen::Vector3d world =
          moves ? Eigen::Vector3d(rotations[object - 1] * points.local[q] + positions[object - 1])
                : points.local[q];
      const Projection p = camera.Project(world);
      xy[2 * q] = static_cast<float>(p.pixel.x());
      xy[2 * q + 1] = static_cast<float>(p.pixel.y());
      // visibility: in the clip range, inside the image, and the first surface along the ray
      // through its pixel's centre is this point's
      if (object == kNoHit || !(p.depth > camera.near_clip() && p.depth < camera.far_clip())) {
        continue;
      }
      // the pixel is taken from the stored float32 position, so a reader of tracks.npy finds
      // the same pixel (a double 3.9999999 stored as 4.0f must look up pixel 4, not 3)
      const double fx = std::floor(xy[2 * q]), fy = std::floor(xy[2 * q + 1]);
      if (fx < 0 || fy < 0 || fx >= w || fy >= h) continue;
      const RayHit hit = caster.Cast(camera.RayThrough({fx + 0.5, fy + 0.5}));
      if (hit.object != object) continue;
      // the depth of the point's surface plane at the pixel centre, along that pixel's ray
      // d = ((u - cx) / fx, (v - cy) / fy, 1) in the camera frame (so its parameter is depth)
      const Eigen::Vector3d nc =
          camera_from_world *
          (moves ? Eigen::Vector3d(rotations[object - 1] * points.normal[q]) : points.normal[q]);
      const Eigen::Vector3d pc = camera.WorldToCamera(world);
      const Eigen::Vector3d d((fx + 0.5 - camera.cx()) / camera.fx(),
                              (fy + 0.5 - camera.cy()) / camera.fy(), 1.0);
      double expected = p.depth;
      const double nd = nc.dot(d);
      if (std::abs(nd) > 1e-9 * d.norm()) {
        const double s = nc.dot(pc) / nd;
        if (s > 0) expected = s;
      }
      const double seen = camera.WorldToCamera(hit.world_point).z();
      if (std::abs(seen - expected) > options.depth_tolerance * expected) continue;
      visible[q] = 1;
    }
  }
  return tracks;
}

}  // namespace ft::render
