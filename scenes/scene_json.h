#pragma once
// The one place scene structs are (de)serialised. Writers produce ordered JSON (stable key
// order, so files are byte-identical run to run); readers are strict (unknown keys, wrong
// types are ft::InputError naming the field) and only overwrite fields that are present, so
// the same readers apply config-file overrides on top of preset defaults.
#include <cstddef>
#include <filesystem>
#include <utility>
#include <vector>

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

// Reads the object at `key` into *out with the Read() above (ft::InputError if it is missing
// or not an object).
template <class T>
void ReadChild(JsonObjectReader& r, const char* key, T* out) {
  JsonObjectReader child = r.Child(key);
  Read(child, out);
}

// Reads the array of objects at `key` (ft::InputError if it is missing or not one), each
// element with `read_one(element_reader, element*)`, and replaces *out with it.
template <class T, class ReadOne>
void ReadArray(JsonObjectReader& r, const char* key, std::vector<T>* out, ReadOne read_one) {
  const Json& array = r.Array(key);
  std::vector<T> values(array.size());
  for (std::size_t i = 0; i < array.size(); ++i) {
    JsonObjectReader e = r.Element(array, key, i);
    read_one(e, &values[i]);
  }
  *out = std::move(values);
}
// The same with the Read() above for each element.
template <class T>
void ReadArray(JsonObjectReader& r, const char* key, std::vector<T>* out) {
  ReadArray(r, key, out, [](JsonObjectReader& e, T* value) { Read(e, value); });
}

// Checks a TimingSpec / CameraSpec for values the pipeline cannot work with; throws
// ft::InputError naming `where` and the field.
void Validate(const TimingSpec& t, const std::string& where);
void Validate(const CameraSpec& c, const std::string& where);

// scene.json round trip.
void WriteSceneJson(const std::filesystem::path& path, const SceneSpec& scene);
SceneSpec ReadSceneJson(const std::filesystem::path& path);

}  // namespace ft::scenes
