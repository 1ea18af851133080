#pragma once
// The one place scene structs are (de)serialised. Writers produce ordered JSON (stable key
// order, so files are byte-identical run to run); readers are strict (unknown keys, wrong
// types are ft::InputError naming the field) and only overwrite fields that are present, so
// the same readers apply config-file overrides on top of preset defaults.
#include <filesystem>

#include "core/json_io.h"
#include "core/json_reader.h"
#include "scenes/scene_spec.h"

namespace ft::scenes {

OrderedJson ToJson(const MaterialSpec& m);
OrderedJson ToJson(const FloorSpec& f);
OrderedJson ToJson(const CameraSpec& c);
OrderedJson ToJson(const LightSpec& l);
OrderedJson ToJson(const VelocityLaw& v);
OrderedJson ToJson(const TimingSpec& t);
OrderedJson ToJson(const ObjectSpec& o, int instance_id);
OrderedJson ToJson(const SceneSpec& s);

void Read(JsonObjectReader& r, MaterialSpec* m);
void Read(JsonObjectReader& r, FloorSpec* f);
void Read(JsonObjectReader& r, CameraSpec* c);
void Read(JsonObjectReader& r, LightSpec* l);
void Read(JsonObjectReader& r, VelocityLaw* v);
void Read(JsonObjectReader& r, TimingSpec* t);
void Read(JsonObjectReader& r, ObjectSpec* o);
void Read(JsonObjectReader& r, SceneSpec* s);

// Checks a TimingSpec / CameraSpec for values the pipeline cannot work with; throws
// ft::InputError naming `where` and the field.
void Validate(const TimingSpec& t, const std::string& where);
void Validate(const CameraSpec& c, const std::string& where);

// scene.json round trip.
void WriteSceneJson(const std::filesystem::path& path, const SceneSpec& scene);
SceneSpec ReadSceneJson(const std::filesystem::path& path);

}  // namespace ft::scenes
