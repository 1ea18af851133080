// The rendered instance ids (the label pass, pixel centres) against an independent reference:
// a per-pixel ray cast, in double precision, of the analytic shapes the physics simulates
// (spheres, cylinders with their caps, boxes) and the floor plane, written here from the shape
// definitions of scenes/shape.h and sharing no code with render/ray_cast.h. Scenes of two
// generators' configurations, several frames of a physics rollout (the first compiled-in
// engine; synthetic motion without one). Per object with at least kMinPixels reference pixels:
// IoU of its rendered and reference pixel sets, per primitive class mean >= 0.995 and
// min >= 0.985.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "render/rollout_renderer.h"
#include "render_test_util.h"
#include "scenes/preset.h"
#include "scenes/scene_sampler.h"
#include "sim/engine_registry.h"
#include "sim/future_rollout.h"

namespace ft::render {
namespace {

constexpr int kMinPixels = 100;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Nearest t > 0 of the ray o + t d (object-local frame, unit d) into the shape of half size h
// (sphere radius, cylinder radius and half height, box half edge), or +inf.
double Sphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double h) {
  const double b = o.dot(d);
  const Eigen::Vector3d closest = o - b * d;
  const double s = h * h - closest.squaredNorm();
  if (s < 0.0) return kInf;
  const double t = -b - std::sqrt(s);
  return t > 0.0 ? t : kInf;
}

// The slab |x_axis| <= h of the ray: [t0, t1] (empty when t0 > t1).
void Slab(double o, double d, double h, double* t0, double* t1) {
  if (d == 0.0) {
    if (std::abs(o) > h) *t0 = kInf, *t1 = -kInf;
    return;
  }
  double a = (-h - o) / d, b = (h - o) / d;
  if (a > b) std::swap(a, b);
  *t0 = std::max(*t0, a);
  *t1 = std::min(*t1, b);
}

double Box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double h) {
  double t0 = -kInf, t1 = kInf;
  for (int k = 0; k < 3; ++k) Slab(o[k], d[k], h, &t0, &t1);
  return t0 <= t1 && t0 > 0.0 ? t0 : kInf;
}

double Cylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double h) {
  double t0 = -kInf, t1 = kInf;
  Slab(o.z(), d.z(), h, &t0, &t1);
  const double a = d.head<2>().squaredNorm();
  const double c = o.head<2>().squaredNorm() - h * h;
  if (a == 0.0) {
    if (c > 0.0) return kInf;
  } else {
    const double b = o.head<2>().dot(d.head<2>()) / a;
    const double s = b * b - c / a;
    if (s < 0.0) return kInf;
    t0 = std::max(t0, -b - std::sqrt(s));
    t1 = std::min(t1, -b + std::sqrt(s));
  }
  return t0 <= t1 && t0 > 0.0 ? t0 : kInf;
}

// The reference id image: 0 floor or nothing, i = scene.objects[i - 1].
std::vector<int> ReferenceIds(const Camera& camera, const scenes::SceneSpec& scene,
                              const scenes::Trajectory& trajectory, int t) {
  const int w = camera.width(), h = camera.height();
  std::vector<int> ids(static_cast<std::size_t>(w) * h, 0);
  const Eigen::Matrix3d& r = camera.world_from_camera();
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const Eigen::Vector3d d = (r * Eigen::Vector3d((i + 0.5 - camera.cx()) / camera.fx(),
                                                     (j + 0.5 - camera.cy()) / camera.fy(), 1.0))
                                    .normalized();
      double best = kInf;
      int id = 0;
      for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        const auto& object = scene.objects[k];
        const Eigen::Matrix3d local_from_world =
            trajectory.Rotation(t, static_cast<int>(k)).normalized().toRotationMatrix().transpose();
        const Eigen::Vector3d o =
            local_from_world * (camera.position() - trajectory.Position(t, static_cast<int>(k)));
        const Eigen::Vector3d ld = local_from_world * d;
        const double half = 0.5 * object.scale;
        double hit = kInf;
        switch (object.shape) {
          case scenes::Shape::kSphere:
            hit = Sphere(o, ld, half);
            break;
          case scenes::Shape::kCylinder:
            hit = Cylinder(o, ld, half);
            break;
          case scenes::Shape::kCube:
            hit = Box(o, ld, half);
            break;
          default:
            ADD_FAILURE() << "the reference has no mesh shapes";
        }
        if (hit < best) {
          best = hit;
          id = static_cast<int>(k) + 1;
        }
      }
      // the floor in front of every object hides it (objects rest on it, so only at contact)
      if (d.z() < 0.0 && -camera.position().z() / d.z() < best) id = 0;
      ids[static_cast<std::size_t>(j) * w + i] = id;
    }
  }
  return ids;
}

scenes::Trajectory Rollout(const scenes::SceneSpec& scene, int frames) {
  for (const char* name : {"bullet", "ode"}) {
    if (!sim::Engines().Contains(name)) continue;
    const auto engine = sim::MakeEngine(name);
    return sim::RollOutFuture(*engine, scene, 0).trajectory;
  }
  return testing::SyntheticTrajectory(scene, frames);
}

class SilhouetteTest : public testing::SharedRolloutRendererTest<::testing::Test> {};

TEST_F(SilhouetteTest, MasksMatchTheAnalyticShapes) {
  scenes::PresetConfig crowded = scenes::PresetByName("movi-a");
  crowded.min_objects = crowded.max_objects = 10;
  const std::vector<std::pair<scenes::PresetConfig, std::vector<std::uint64_t>>> configs = {
      {scenes::PresetByName("movi-a"), {101, 102, 103, 104}}, {crowded, {201, 202, 203, 204}}};
  struct Stats {
    int objects = 0;
    double sum = 0.0, min = 1.0;
  };
  std::map<scenes::Shape, Stats> stats;
  long pixels = 0, agree = 0;
  for (const auto& [config, seeds] : configs) {
    for (std::uint64_t seed : seeds) {
      const scenes::SceneSpec scene = scenes::SampleScene(config, seed);
      renderer_->BeginScene(scene);
      const scenes::Trajectory trajectory = Rollout(scene, 24);
      for (int t : {0, 6, 12, 23}) {
        if (t >= trajectory.frames()) continue;
        Frame frame;
        renderer_->RenderFrame(trajectory, t, false, true, false, &frame);
        const std::vector<int> reference = ReferenceIds(renderer_->camera(), scene, trajectory, t);
        const std::size_t n = scene.objects.size();
        std::vector<long> inter(n + 1, 0), rendered(n + 1, 0), expected(n + 1, 0);
        for (std::size_t p = 0; p < reference.size(); ++p) {
          const int a = frame.ids[p], b = reference[p];
          ++rendered[a];
          ++expected[b];
          if (a == b) ++inter[a];
          ++pixels;
          agree += a == b;
        }
        for (std::size_t k = 1; k <= n; ++k) {
          if (expected[k] < kMinPixels) continue;
          const double iou = static_cast<double>(inter[k]) / (rendered[k] + expected[k] - inter[k]);
          Stats& s = stats[scene.objects[k - 1].shape];
          ++s.objects;
          s.sum += iou;
          s.min = std::min(s.min, iou);
        }
      }
    }
  }
  std::printf("[silhouette] pixels agreeing with the analytic reference: %.4f%%\n",
              100.0 * agree / pixels);
  for (const auto& [shape, s] : stats) {
    std::printf("[silhouette] %-8s %3d objects: IoU mean %.5f min %.5f\n", scenes::ShapeName(shape),
                s.objects, s.sum / s.objects, s.min);
    EXPECT_GE(s.sum / s.objects, 0.995) << scenes::ShapeName(shape);
    EXPECT_GE(s.min, 0.985) << scenes::ShapeName(shape);
  }
  EXPECT_EQ(stats.size(), 3u);
}

}  // namespace
}  // namespace ft::render
