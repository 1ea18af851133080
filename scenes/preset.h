#pragma once
// Scene presets: the distributions scenes are drawn from. A preset is a plain struct with
// in-class defaults (the movi-a numbers from Kubric's movi_ab worker and KuBasic assets);
// a JSON config file may override any field, and an unknown key is an error.
#include <filesystem>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "scenes/scene_spec.h"

namespace ft::scenes {

struct ColorOption {
  std::string name;
  Eigen::Vector3d rgb255 = Eigen::Vector3d::Zero();  // sRGB bytes 0..255
};

struct SizeOption {
  std::string name;
  double scale = 1.0;
};

struct PresetConfig {
  std::string name = "movi-a";
  int min_objects = 3;  // count ~ U{min_objects..max_objects}
  int max_objects = 10;
  // drawn uniformly: primitive names (cube, cylinder, sphere) and procedural mesh shapes
  // (capsule, cone, gear, torus, torus_knot); every mesh file in mesh_dir joins the pool
  std::vector<std::string> shapes = {"cube", "cylinder", "sphere"};
  std::string mesh_dir;
  std::vector<SizeOption> sizes = {{"small", 0.7}, {"large", 1.4}};
  std::vector<ColorOption> colors = {{"blue", {42, 75, 215}},  {"brown", {129, 74, 25}},
                                     {"cyan", {41, 208, 208}}, {"gray", {87, 87, 87}},
                                     {"green", {29, 105, 20}}, {"purple", {129, 38, 192}},
                                     {"red", {173, 35, 35}},   {"yellow", {255, 238, 5}}};
  std::vector<MaterialSpec> materials = {{"metal", 0.4, 0.3, 2.7, true},
                                         {"rubber", 0.8, 0.7, 1.1, false}};
  // objects are placed uniformly in this box, shrunk by each rotated object's AABB
  Eigen::Vector3d spawn_min = Eigen::Vector3d(-5, -5, 1);
  Eigen::Vector3d spawn_max = Eigen::Vector3d(5, 5, 5);
  int max_placement_tries = 100;  // per object, before the whole scene is resampled
  int max_scene_attempts = 1000;  // whole-scene resamples before giving up
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -10);
  FloorSpec floor;
  CameraSpec camera;  // base pose; position jittered by U[0, camera_jitter)^3
  double camera_jitter = 1.0;
  std::vector<LightSpec> lights = {
      {"sun", {11.6608, -6.62799, 25.8232}, {1.0, 1.0, 1.0}, 0.45},
      {"key", {6.44671, -2.90517, 4.2584}, {1.0, 237.0 / 255, 208.0 / 255}, 100.0},
      {"fill", {-4.67112, -4.0136, 3.01122}, {194.0 / 255, 208.0 / 255, 1.0}, 30.0},
      {"back", {-1.1685, 2.64602, 5.81574}, {1.0, 1.0, 1.0}, 50.0}};
  double light_jitter = 1.0;  // each light position += U[0, light_jitter)^3
  VelocityLaw velocity;
  TimingSpec timing;
};

// Names of the built-in presets ("movi-a", "movi-a-ood"). movi-a-ood is movi-a with the
// shapes drawn from the procedural set, disjoint from movi-a's.
std::vector<std::string> PresetNames();
// Defaults of a built-in preset; throws ft::InputError listing the valid names.
PresetConfig PresetByName(const std::string& name);

// Applies the overrides in JSON object `j` (read from `where`) on top of `config`.
// Throws ft::InputError naming `where`, the field and the expectation on any error.
void ApplyOverrides(const Json& j, const std::string& where, PresetConfig* config);
// Reads a JSON config file and applies it on top of `config`.
void ApplyConfigFile(const std::filesystem::path& path, PresetConfig* config);
// Checks ranges (counts, sizes, box, timing); throws ft::InputError naming `where`.
void Validate(const PresetConfig& config, const std::string& where);

// The fully resolved config, for manifests.
OrderedJson ToJson(const PresetConfig& config);

}  // namespace ft::scenes
