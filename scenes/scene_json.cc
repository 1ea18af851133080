#include "scenes/scene_json.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "scenes/shape_pool.h"

namespace ft::scenes {

namespace {

// Ranges the physics engines and the renderer are sane in: beyond them a scene from outside is
// refused (a 10^9 m/s velocity or a 10^300 m position makes no scene worth simulating).
constexpr double kMaxCoordinate = 1e4;    // m, every position
constexpr double kMaxSpeed = 1e3;         // m/s, each velocity component
constexpr double kMaxAcceleration = 1e3;  // m/s^2, each gravity component
constexpr double kMaxScale = 1e3;
constexpr double kMaxMass = 1e6;  // kg

// `field` names the value in messages ("'scene.json': objects[0].position").
void CheckWithin(const Eigen::Vector3d& v, double limit, const std::string& field,
                 const char* unit) {
  if (!(v.array().abs() <= limit).all()) {
    std::ostringstream os;
    os << field << ": expected each component within +-" << limit << " " << unit << ", got ["
       << v.x() << ", " << v.y() << ", " << v.z() << "]";
    throw InputError(os.str());
  }
}

OrderedJson Vec(const Eigen::Vector3d& v) { return OrderedJson::array({v.x(), v.y(), v.z()}); }

OrderedJson Mat(const Eigen::Matrix3d& m) {
  OrderedJson rows = OrderedJson::array();
  for (int i = 0; i < 3; ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2)});
  return rows;
}

// quaternions are stored w, x, y, z
OrderedJson Quat(const Eigen::Quaterniond& q) {
  return OrderedJson::array({q.w(), q.x(), q.y(), q.z()});
}

}  // namespace

OrderedJson ToJson(const MaterialSpec& m) {
  return {{"name", m.name},
          {"friction", m.friction},
          {"restitution", m.restitution},
          {"density", m.density},
          {"metallic", m.metallic}};
}

OrderedJson ToJson(const FloorSpec& f) {
  return {
      {"friction", f.friction}, {"restitution", f.restitution}, {"color_rgb", Vec(f.color_rgb)}};
}

OrderedJson ToJson(const CameraSpec& c) {
  const Eigen::Matrix3d r = c.WorldFromCameraRotation();
  return {{"position", Vec(c.position)},
          {"look_at", Vec(c.look_at)},
          {"up", Vec(c.up)},
          {"focal_length_mm", c.focal_length_mm},
          {"sensor_width_mm", c.sensor_width_mm},
          {"width", c.width},
          {"height", c.height},
          {"near_clip", c.near_clip},
          {"far_clip", c.far_clip},
          {"K", Mat(c.Intrinsics())},
          {"R_world_from_camera", Mat(r)},
          {"convention",
           "camera x right, y down, z forward; pixel (i, j) centre at (i + 0.5, j + 0.5)"}};
}

OrderedJson ToJson(const LightSpec& l) {
  return {{"name", l.name},
          {"position", Vec(l.position)},
          {"color_rgb", Vec(l.color_rgb)},
          {"intensity", l.intensity}};
}

OrderedJson ToJson(const VelocityLaw& v) {
  return {{"min", Vec(v.min)}, {"max", Vec(v.max)}, {"toward_origin", v.toward_origin}};
}

OrderedJson ToJson(const TimingSpec& t) {
  return {{"frames", t.frames}, {"fps", t.fps}, {"substeps", t.substeps}};
}

OrderedJson ToJson(const ObjectSpec& o, int instance_id) {
  OrderedJson j = {{"instance_id", instance_id}, {"shape", ShapeName(o.shape)}};
  if (o.shape == Shape::kMesh) {
    j["mesh"] = {{"name", o.mesh->name}, {"source", o.mesh->source}, {"sha256", o.mesh->sha256}};
  }
  OrderedJson rest = {{"size_label", o.size_label},     {"scale", o.scale},
                      {"color_name", o.color_name},     {"color_rgb", Vec(o.color_rgb)},
                      {"material", ToJson(o.material)}, {"mass", o.mass},
                      {"position", Vec(o.position)},    {"rotation_wxyz", Quat(o.rotation)}};
  for (auto& [k, v] : rest.items()) j[k] = v;
  return j;
}

OrderedJson ToJson(const SceneSpec& s) {
  OrderedJson objects = OrderedJson::array();
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    objects.push_back(ToJson(s.objects[i], static_cast<int>(i + 1)));
  }
  OrderedJson lights = OrderedJson::array();
  for (const auto& l : s.lights) lights.push_back(ToJson(l));
  return {{"preset", s.preset},
          {"seed", s.seed},
          {"placement_attempt", s.placement_attempt},
          {"gravity", Vec(s.gravity)},
          {"floor", ToJson(s.floor)},
          {"objects", objects},
          {"camera", ToJson(s.camera)},
          {"lights", lights},
          {"velocity", ToJson(s.velocity)},
          {"timing", ToJson(s.timing)}};
}

void Read(JsonObjectReader& r, MaterialSpec* m) {
  r.Read("name", &m->name);
  r.Read("friction", &m->friction);
  r.Read("restitution", &m->restitution);
  r.Read("density", &m->density);
  r.Read("metallic", &m->metallic);
  r.Finish();
  if (!(m->friction >= 0) || !(m->restitution >= 0 && m->restitution <= 1) || !(m->density > 0)) {
    throw InputError(r.where() + ": expected friction >= 0, 0 <= restitution <= 1, density > 0");
  }
}

void Read(JsonObjectReader& r, FloorSpec* f) {
  r.Read("friction", &f->friction);
  r.Read("restitution", &f->restitution);
  r.Read("color_rgb", &f->color_rgb);
  r.Finish();
}

void Read(JsonObjectReader& r, CameraSpec* c) {
  r.Read("position", &c->position);
  r.Read("look_at", &c->look_at);
  r.Read("up", &c->up);
  r.Read("focal_length_mm", &c->focal_length_mm);
  r.Read("sensor_width_mm", &c->sensor_width_mm);
  r.Read("width", &c->width);
  r.Read("height", &c->height);
  r.Read("near_clip", &c->near_clip);
  r.Read("far_clip", &c->far_clip);
  // derived values written alongside for readers of scene.json; recomputed, never trusted
  r.Has("K");
  r.Has("R_world_from_camera");
  r.Has("convention");
  r.Finish();
  Validate(*c, r.where());
}

void Read(JsonObjectReader& r, LightSpec* l) {
  r.Read("name", &l->name);
  r.Read("position", &l->position);
  r.Read("color_rgb", &l->color_rgb);
  r.Read("intensity", &l->intensity);
  r.Finish();
}

void Read(JsonObjectReader& r, VelocityLaw* v) {
  r.Read("min", &v->min);
  r.Read("max", &v->max);
  r.Read("toward_origin", &v->toward_origin);
  r.Finish();
  CheckWithin(v->min, kMaxSpeed, r.FieldName("min"), "m/s");
  CheckWithin(v->max, kMaxSpeed, r.FieldName("max"), "m/s");
  if (!(v->min.array() <= v->max.array()).all()) {
    throw InputError(r.where() + ": expected min <= max componentwise");
  }
}

void Read(JsonObjectReader& r, TimingSpec* t) {
  r.Read("frames", &t->frames);
  r.Read("fps", &t->fps);
  r.Read("substeps", &t->substeps);
  r.Finish();
  Validate(*t, r.where());
}

void Validate(const TimingSpec& t, const std::string& where) {
  if (t.frames < 2)
    throw InputError(where + ": frames must be >= 2, got " + std::to_string(t.frames));
  if (t.frames > 10000) throw InputError(where + ": frames must be <= 10000");
  if (!(t.fps > 0)) throw InputError(where + ": fps must be > 0");
  if (t.substeps < 1 || t.substeps > 10000)
    throw InputError(where + ": substeps must be in 1..10000");
}

void Validate(const CameraSpec& c, const std::string& where) {
  if (c.width < 1 || c.height < 1 || c.width > 2048 || c.height > 2048) {
    throw InputError(where + ": resolution must be within 1..2048 px, got " +
                     std::to_string(c.width) + "x" + std::to_string(c.height));
  }
  if (!(c.focal_length_mm > 0) || !(c.sensor_width_mm > 0)) {
    throw InputError(where + ": focal_length_mm and sensor_width_mm must be > 0");
  }
  if (!(c.near_clip > 0) || !(c.far_clip > c.near_clip)) {
    throw InputError(where + ": expected 0 < near_clip < far_clip");
  }
  const std::string field = where + (where.find(": ") != std::string::npos ? "." : ": ");
  CheckWithin(c.position, kMaxCoordinate, field + "position", "m");
  CheckWithin(c.look_at, kMaxCoordinate, field + "look_at", "m");
  if ((c.look_at - c.position).cross(c.up).norm() < 1e-9) {
    throw InputError(where + ": the camera must not look along its up vector");
  }
}

void Read(JsonObjectReader& r, ObjectSpec* o) {
  r.Has("instance_id");
  std::string shape = ShapeName(o->shape);
  r.Read("shape", &shape);
  o->shape = ShapeFromName(shape);
  if (o->shape == Shape::kMesh) {
    JsonObjectReader mesh = r.Child("mesh");
    std::string name, source, sha256;
    mesh.Read("name", &name);
    mesh.Read("source", &source);
    mesh.Read("sha256", &sha256);
    mesh.Finish();
    o->mesh = ResolveMeshShape(name, source, sha256, mesh.where());
  }
  r.Read("size_label", &o->size_label);
  r.Read("scale", &o->scale);
  r.Read("color_name", &o->color_name);
  r.Read("color_rgb", &o->color_rgb);
  ReadChild(r, "material", &o->material);
  r.Read("mass", &o->mass);
  r.Read("position", &o->position);
  r.Read("rotation_wxyz", &o->rotation);
  r.Finish();
  if (!(o->scale > 0 && o->scale <= kMaxScale) || !(o->mass > 0 && o->mass <= kMaxMass)) {
    throw InputError(r.where() + ": expected 0 < scale <= " + std::to_string(int(kMaxScale)) +
                     " and 0 < mass <= " + std::to_string(int(kMaxMass)) + " kg");
  }
  CheckWithin(o->position, kMaxCoordinate, r.FieldName("position"), "m");
}

void Read(JsonObjectReader& r, SceneSpec* s) {
  r.Read("preset", &s->preset);
  r.Read("seed", &s->seed);
  r.Read("placement_attempt", &s->placement_attempt);
  r.Read("gravity", &s->gravity);
  ReadChild(r, "floor", &s->floor);
  ReadArray(r, "objects", &s->objects);
  ReadChild(r, "camera", &s->camera);
  ReadArray(r, "lights", &s->lights);
  ReadChild(r, "velocity", &s->velocity);
  ReadChild(r, "timing", &s->timing);
  r.Has("futures");  // the generator's record of each future's seed and velocities
  r.Finish();
  CheckWithin(s->gravity, kMaxAcceleration, r.FieldName("gravity"), "m/s^2");
}

void WriteSceneJson(const std::filesystem::path& path, const SceneSpec& scene) {
  WriteJsonFile(path, ToJson(scene));
}

SceneSpec ReadSceneJson(const std::filesystem::path& path) {
  const Json j = ReadJsonFile(path);
  SceneSpec s;
  JsonObjectReader r(j, path.string());
  Read(r, &s);
  return s;
}

}  // namespace ft::scenes
