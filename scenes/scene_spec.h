#pragma once
// The immutable description of one sampled scene: what was drawn, never what happened.
// A SceneSpec is produced by the scene sampler, written to scene.json, and consumed by the
// physics engines and the renderer (which never modify it). All units SI (m, kg, s); world
// frame z up.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scenes/shape.h"
#include "scenes/triangle_mesh.h"

namespace ft::scenes {

// Surface material and its contact coefficients (combined by product between two bodies).
struct MaterialSpec {
  std::string name;  // "metal", "rubber"
  double friction = 0.5;
  double restitution = 0.5;
  double density = 1.0;   // kg / m^3 (relative, as in Kubric's KuBasic assets)
  bool metallic = false;  // shiny specular rendering
};

// The geometry of a mesh shape (Shape::kMesh), shared read-only by every object using it.
struct MeshShape {
  std::string name;     // "torus" (procedural) or a user mesh's file stem
  std::string source;   // "procedural" or the mesh file's path
  std::string sha256;   // procedural: of the normalised mesh; file: of the file's bytes
  TriangleMesh mesh;    // normalised (unit bounding box, centre of mass at the origin): drawn
                        // and ray-cast for tracks
  TriangleMesh hull;    // convex hull of `mesh`: the collision shape in both engines
  MassProperties unit;  // of `mesh` at scale 1 and unit density
};

// One rigid object. Its pose at frame 0 is (position, rotation).
struct ObjectSpec {
  Shape shape = Shape::kCube;
  std::shared_ptr<const MeshShape> mesh;                // set iff shape == Shape::kMesh
  std::string size_label;                               // "small" / "large"
  double scale = 1.0;                                   // multiplies the unit shape's lengths
  std::string color_name;                               // CLEVR colour name
  Eigen::Vector3d color_rgb = Eigen::Vector3d::Ones();  // sRGB in 0..1 (byte value / 255)
  MaterialSpec material;
  double mass = 1.0;                                   // kg = UnitVolume * density * scale^3
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // centre of mass, m
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // world from local
};

// The static floor: the plane z = 0.
struct FloorSpec {
  double friction = 0.3;
  double restitution = 0.5;
  Eigen::Vector3d color_rgb = Eigen::Vector3d::Constant(128.0 / 255.0);
};

// A pinhole camera looking at `look_at` with world up +z.
// Image convention (stated once, here): x right, y down, the centre of pixel (i, j) is at
// (i + 0.5, j + 0.5); the camera frame is x right, y down, z forward (OpenCV).
struct CameraSpec {
  Eigen::Vector3d position = Eigen::Vector3d(7.48113, -6.50764, 5.34367);
  Eigen::Vector3d look_at = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double focal_length_mm = 35.0;
  double sensor_width_mm = 32.0;
  int width = 256;   // px
  int height = 256;  // px
  double near_clip = 0.1;
  double far_clip = 1000.0;

  // Intrinsics K (px): fx = fy = focal / sensor_width * width, cx = width / 2, cy = height / 2.
  Eigen::Matrix3d Intrinsics() const;
  // Rotation camera-to-world: columns are the camera's x (right), y (down), z (forward) axes.
  Eigen::Matrix3d WorldFromCameraRotation() const;
};

// A light of the CLEVR rig, aimed at the origin.
struct LightSpec {
  std::string name;  // "sun", "key", "fill", "back"
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d color_rgb = Eigen::Vector3d::Ones();
  double intensity = 1.0;
};

// The law that draws each future's initial velocities (angular velocity is always zero):
// v = U(min, max) - (x, y, 0) if toward_origin, else U(min, max).
struct VelocityLaw {
  Eigen::Vector3d min = Eigen::Vector3d(-4, -4, 0);
  Eigen::Vector3d max = Eigen::Vector3d(4, 4, 0);
  bool toward_origin = true;
};

// Time sampling of a rollout: frame k is the state at t = k / fps; frame 0 = initial state.
struct TimingSpec {
  int frames = 24;
  double fps = 12.0;
  int substeps = 20;  // physics steps per frame (dt = 1 / (fps * substeps) = 1/240 s)

  double StepSeconds() const { return 1.0 / (fps * substeps); }
};

struct SceneSpec {
  std::string preset = "movi-a";
  std::uint64_t seed = 0;     // the scene's counter-based seed
  int placement_attempt = 0;  // whole-scene resamples needed before placement succeeded
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -10);
  FloorSpec floor;
  std::vector<ObjectSpec> objects;  // object i of the spec has instance id i + 1
  CameraSpec camera;
  std::vector<LightSpec> lights;
  VelocityLaw velocity;
  TimingSpec timing;
};

// Per-object initial linear velocities (m/s) of one future, in object order.
using InitialVelocities = std::vector<Eigen::Vector3d>;

}  // namespace ft::scenes
