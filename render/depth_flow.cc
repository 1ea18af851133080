#include "render/depth_flow.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/error.h"
#include "render/pose.h"
#include "render/ray_cast.h"

namespace ft::render {
namespace {

void CheckLabels(const LabelView& labels, const char* fn) {
  if (labels.ids == nullptr || labels.depth == nullptr) {
    throw InputError(std::string("render::") + fn + ": the label view has no id or depth buffer");
  }
}

}  // namespace

void PixelRays::Make(const Camera& cam) {
  const Eigen::Matrix3d& r = cam.world_from_camera();
  std::vector<double> k = {static_cast<double>(cam.width()),
                           static_cast<double>(cam.height()),
                           cam.fx(),
                           cam.fy(),
                           cam.cx(),
                           cam.cy()};
  k.insert(k.end(), r.data(), r.data() + 9);
  if (k == key) return;
  key = std::move(k);
  const int w = cam.width(), h = cam.height();
  const std::size_t pixels = static_cast<std::size_t>(w) * h;
  camera.resize(pixels);
  norm.resize(pixels);
  world.resize(pixels);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const std::size_t p = static_cast<std::size_t>(j) * w + i;
      const Eigen::Vector3d d((i + 0.5 - cam.cx()) / cam.fx(), (j + 0.5 - cam.cy()) / cam.fy(),
                              1.0);
      camera[p] = d;
      norm[p] = d.norm();
      world[p] = r * d / d.norm();
    }
  }
}

void DistanceDepth(const Camera& camera, const PixelRays& rays, const SceneRayCaster& caster,
                   const LabelView& labels, double* out) {
  CheckLabels(labels, "DistanceDepth()");
  const int w = camera.width(), h = camera.height();
  FT_CHECK(rays.norm.size() == static_cast<std::size_t>(w) * h);
  const double cz = camera.position().z();
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const std::size_t p = static_cast<std::size_t>(j) * w + i;
      const float z = labels.depth[p];
      const int id = labels.ids[p];
      if (!(z > 0.0f)) {
        out[p] = std::numeric_limits<double>::infinity();
        continue;
      }
      double distance = z * rays.norm[p];  // the label pass's, where no exact cast applies
      if (id == kFloorId) {
        // the floor plane z = 0, exactly: camera centre + s * (R d / |d|)
        const double dz = rays.world[p].z();
        if (dz < 0.0) distance = -cz / dz;
      } else {
        if (id > caster.objects()) {
          throw InputError("render::DistanceDepth(): pixel (" + std::to_string(i) + ", " +
                           std::to_string(j) + ") has id " + std::to_string(id) + " of a " +
                           std::to_string(caster.objects()) + "-object scene");
        }
        Ray ray;
        ray.origin = camera.position();
        ray.direction = rays.world[p];
        const RayHit hit = caster.CastObject(ray, id);
        if (hit.object == id) distance = hit.distance;
      }
      out[p] = distance;
    }
  }
}

void SurfaceFlow(const Camera& camera, const PixelRays& rays, const scenes::Trajectory& trajectory,
                 int from, int to, const LabelView& labels, const double* distance, float* out) {
  CheckLabels(labels, "SurfaceFlow()");
  FT_CHECK(distance != nullptr);
  FT_CHECK(rays.norm.size() == static_cast<std::size_t>(camera.width()) * camera.height());
  if (from < 0 || to < 0 || from >= trajectory.frames() || to >= trajectory.frames()) {
    throw InputError("render::SurfaceFlow(): frames " + std::to_string(from) + " -> " +
                     std::to_string(to) + " of a " + std::to_string(trajectory.frames()) +
                     "-frame trajectory");
  }
  // per object, the camera-frame rigid motion from frame `from` to frame `to`:
  // c' = A c + b with A = Rcw R_to R_from^T Rwc, b = Rcw (R_to R_from^T (C - p_from) + p_to - C)
  const int n = trajectory.objects();
  const Eigen::Matrix3d& rwc = camera.world_from_camera();
  const Eigen::Matrix3d rcw = rwc.transpose();
  const Eigen::Vector3d& c = camera.position();
  std::vector<Eigen::Matrix3d> a(n);
  std::vector<Eigen::Vector3d> b(n);
  for (int k = 0; k < n; ++k) {
    const Eigen::Matrix3d r0 = trajectory.Rotation(from, k).normalized().toRotationMatrix();
    const Eigen::Matrix3d r1 = trajectory.Rotation(to, k).normalized().toRotationMatrix();
    const Eigen::Matrix3d motion = r1 * r0.transpose();
    a[k] = rcw * motion * rwc;
    b[k] = rcw * (motion * (c - trajectory.Position(from, k)) + trajectory.Position(to, k) - c);
  }
  const int w = camera.width(), h = camera.height();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const std::size_t p = static_cast<std::size_t>(j) * w + i;
      float* f = out + 2 * p;
      const int id = labels.ids[p];
      const float z = labels.depth[p];
      if (id == kFloorId || !(z > 0.0f) || from == to) {
        f[0] = f[1] = 0.0f;
        continue;
      }
      if (id > n) {
        throw InputError("render::SurfaceFlow(): pixel (" + std::to_string(i) + ", " +
                         std::to_string(j) + ") has id " + std::to_string(id) + " of a " +
                         std::to_string(n) + "-object trajectory");
      }
      const Eigen::Vector3d& d = rays.camera[p];
      const Eigen::Vector3d moved = a[id - 1] * ((distance[p] / rays.norm[p]) * d) + b[id - 1];
      double dx = nan, dy = nan;
      if (moved.z() > 0.0) {
        dx = camera.fx() * moved.x() / moved.z() + camera.cx() - (i + 0.5);
        dy = camera.fy() * moved.y() / moved.z() + camera.cy() - (j + 0.5);
      }
      f[0] = static_cast<float>(dx);
      f[1] = static_cast<float>(dy);
    }
  }
}

void ComputeDepthFlow(const Camera& camera, const scenes::SceneSpec& scene,
                      const MeshLibrary& meshes, const scenes::Trajectory& trajectory,
                      const std::vector<LabelView>& labels, bool depth, bool flow, DepthFlow* out) {
  FT_CHECK(out != nullptr);
  const int frames = trajectory.frames();
  if (static_cast<int>(labels.size()) != frames) {
    throw InputError("render::ComputeDepthFlow(): " + std::to_string(labels.size()) +
                     " label frames for a " + std::to_string(frames) + "-frame trajectory");
  }
  // the buffers are resized, not cleared, so that a reused DepthFlow keeps its memory (every
  // value is written below)
  const std::size_t pixels = static_cast<std::size_t>(camera.width()) * camera.height();
  out->depth.resize(depth ? frames * pixels : 0);
  out->forward_flow.resize(flow ? frames * pixels * 2 : 0);
  out->backward_flow.resize(flow ? frames * pixels * 2 : 0);
  if (!depth && !flow) return;
  out->distance.resize(pixels);
  out->rays.Make(camera);
  for (int t = 0; t < frames; ++t) {
    const SceneRayCaster caster(scene, meshes, PosesAt(trajectory, t));
    DistanceDepth(camera, out->rays, caster, labels[t], out->distance.data());
    if (depth) {
      float* d = &out->depth[t * pixels];
      for (std::size_t p = 0; p < pixels; ++p) d[p] = static_cast<float>(out->distance[p]);
    }
    if (flow) {
      // from = to gives the zeros of the last forward and the first backward frame
      SurfaceFlow(camera, out->rays, trajectory, t, std::min(t + 1, frames - 1), labels[t],
                  out->distance.data(), &out->forward_flow[t * pixels * 2]);
      SurfaceFlow(camera, out->rays, trajectory, t, std::max(t - 1, 0), labels[t],
                  out->distance.data(), &out->backward_flow[t * pixels * 2]);
    }
  }
}

}  // namespace ft::render
