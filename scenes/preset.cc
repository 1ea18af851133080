#include "scenes/preset.h"

#include "core/error.h"
#include "core/json_reader.h"
#include "scenes/procedural_meshes.h"
#include "scenes/scene_json.h"
#include "scenes/shape_pool.h"

namespace ft::scenes {
namespace {

OrderedJson Vec(const Eigen::Vector3d& v) { return OrderedJson::array({v.x(), v.y(), v.z()}); }

// A config override reads only the fields it has (ReadArray / ReadChild when present).
template <typename T, typename... ReadOne>
void ReadListIfPresent(JsonObjectReader& r, const char* key, std::vector<T>* out,
                       ReadOne... read_one) {
  if (r.Has(key)) ReadArray(r, key, out, read_one...);
}
template <typename T>
void ReadChildIfPresent(JsonObjectReader& r, const char* key, T* out) {
  if (r.Has(key)) ReadChild(r, key, out);
}

}  // namespace

std::vector<std::string> PresetNames() { return {"movi-a", "movi-a-ood"}; }

PresetConfig PresetByName(const std::string& name) {
  if (name == "movi-a") return PresetConfig{};
  if (name == "movi-a-ood") {
    PresetConfig c;
    c.name = name;
    c.shapes = ProceduralShapeNames();
    return c;
  }
  std::string valid;
  for (const auto& n : PresetNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw InputError("unknown preset '" + name + "' (valid: " + valid + ")");
}

void ApplyOverrides(const Json& j, const std::string& where, PresetConfig* config) {
  // work on a copy so that a failed override leaves *config untouched
  PresetConfig copy = *config;
  PresetConfig* c = &copy;
  JsonObjectReader r(j, where);
  std::string name = c->name;
  r.Read("name", &name);
  if (name != c->name) {
    throw InputError(r.FieldName("name") + ": a config cannot change the preset (use --preset)");
  }
  r.Read("min_objects", &c->min_objects);
  r.Read("max_objects", &c->max_objects);
  r.Read("shapes", &c->shapes);
  r.Read("mesh_dir", &c->mesh_dir);
  ReadListIfPresent(r, "sizes", &c->sizes, [](JsonObjectReader& e, SizeOption* s) {
    e.Read("name", &s->name);
    e.Read("scale", &s->scale);
    e.Finish();
  });
  ReadListIfPresent(r, "colors", &c->colors, [](JsonObjectReader& e, ColorOption* col) {
    e.Read("name", &col->name);
    e.Read("rgb255", &col->rgb255);
    e.Finish();
  });
  ReadListIfPresent(r, "materials", &c->materials);
  r.Read("spawn_min", &c->spawn_min);
  r.Read("spawn_max", &c->spawn_max);
  r.Read("max_placement_tries", &c->max_placement_tries);
  r.Read("max_scene_attempts", &c->max_scene_attempts);
  r.Read("gravity", &c->gravity);
  ReadChildIfPresent(r, "floor", &c->floor);
  ReadChildIfPresent(r, "camera", &c->camera);
  r.Read("camera_jitter", &c->camera_jitter);
  ReadListIfPresent(r, "lights", &c->lights);
  r.Read("light_jitter", &c->light_jitter);
  ReadChildIfPresent(r, "velocity", &c->velocity);
  ReadChildIfPresent(r, "timing", &c->timing);
  r.Finish();
  Validate(*c, where);
  *config = std::move(copy);
}

void ApplyConfigFile(const std::filesystem::path& path, PresetConfig* config) {
  ApplyOverrides(ReadJsonFile(path), path.string(), config);
}

void Validate(const PresetConfig& c, const std::string& where) {
  auto fail = [&](const std::string& what) { throw InputError(where + ": " + what); };
  if (c.min_objects < 1) fail("min_objects must be >= 1, got " + std::to_string(c.min_objects));
  if (c.max_objects < c.min_objects) fail("max_objects must be >= min_objects");
  if (c.max_objects > 255) fail("max_objects must be <= 255 (instance ids are 8-bit)");
  for (const auto& s : c.shapes) CheckShapeName(s, where + ": shapes");
  if (c.sizes.empty()) fail("sizes must not be empty");
  for (const auto& s : c.sizes) {
    if (!(s.scale > 0)) fail("sizes: scale must be > 0");
  }
  if (c.colors.empty()) fail("colors must not be empty");
  if (c.materials.empty()) fail("materials must not be empty");
  if (!(c.spawn_min.array() < c.spawn_max.array()).all()) fail("spawn_min must be < spawn_max");
  if (c.max_placement_tries < 1) fail("max_placement_tries must be >= 1");
  if (c.max_scene_attempts < 1) fail("max_scene_attempts must be >= 1");
  if (!(c.camera_jitter >= 0) || !(c.light_jitter >= 0)) fail("jitters must be >= 0");
  Validate(c.timing, where + ": timing");
  Validate(c.camera, where + ": camera");
}

OrderedJson ToJson(const PresetConfig& c) {
  OrderedJson sizes = OrderedJson::array(), colors = OrderedJson::array(),
              materials = OrderedJson::array(), lights = OrderedJson::array();
  for (const auto& s : c.sizes) sizes.push_back({{"name", s.name}, {"scale", s.scale}});
  for (const auto& col : c.colors)
    colors.push_back({{"name", col.name}, {"rgb255", Vec(col.rgb255)}});
  for (const auto& m : c.materials) materials.push_back(ToJson(m));
  for (const auto& l : c.lights) lights.push_back(ToJson(l));
  OrderedJson camera = ToJson(c.camera);
  camera.erase("K");
  camera.erase("R_world_from_camera");
  camera.erase("convention");
  return {{"name", c.name},
          {"min_objects", c.min_objects},
          {"max_objects", c.max_objects},
          {"shapes", c.shapes},
          {"mesh_dir", c.mesh_dir},
          {"sizes", sizes},
          {"colors", colors},
          {"materials", materials},
          {"spawn_min", Vec(c.spawn_min)},
          {"spawn_max", Vec(c.spawn_max)},
          {"max_placement_tries", c.max_placement_tries},
          {"max_scene_attempts", c.max_scene_attempts},
          {"gravity", Vec(c.gravity)},
          {"floor", ToJson(c.floor)},
          {"camera", camera},
          {"camera_jitter", c.camera_jitter},
          {"lights", lights},
          {"light_jitter", c.light_jitter},
          {"velocity", ToJson(c.velocity)},
          {"timing", ToJson(c.timing)}};
}

}  // namespace ft::scenes
