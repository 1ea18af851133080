#pragma once
// Strict reading of JSON objects into plain config structs. Every key a reader does not
// consume is an error (Mitsuba's unused-property check), and every type error names the
// file, the field path and the expected type:
//   config.json: camera.focal_length_mm: expected a number, got "35"
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/json_io.h"

namespace ft {

class JsonObjectReader {
 public:
  // `where` names the source and the path to this object ("cfg.json", "cfg.json: camera").
  JsonObjectReader(const Json& object, std::string where);

  // Overwrites *out with the value at `key` when present; leaves it unchanged otherwise.
  void Read(const char* key, double* out);
  void Read(const char* key, int* out);
  void Read(const char* key, bool* out);
  void Read(const char* key, std::string* out);
  void Read(const char* key, std::vector<std::string>* out);
  void Read(const char* key, std::uint64_t* out);
  void Read(const char* key, Eigen::Vector3d* out);
  // A unit quaternion stored as [w, x, y, z].
  void Read(const char* key, Eigen::Quaterniond* out);

  // True (and marks the key used) if `key` is present.
  bool Has(const char* key);
  // The sub-object at `key` (error if not an object). Marks the key used.
  JsonObjectReader Child(const char* key);
  // The array at `key` (error if not an array). Marks the key used.
  const Json& Array(const char* key);
  // Reader for element `i` of an array that must hold objects.
  JsonObjectReader Element(const Json& array, const char* key, std::size_t i) const;

  // Throws ft::InputError if any key was not consumed, listing the valid ones.
  void Finish() const;

  const std::string& where() const { return where_; }
  // "where: key" or "where.key", for messages about a field.
  std::string FieldName(const char* key) const;

 private:
  const Json* Find(const char* key);
  [[noreturn]] void TypeError(const char* key, const char* expected, const Json& got) const;

  const Json& object_;
  std::string where_;
  std::vector<std::string> used_;   // keys present and consumed
  std::vector<std::string> known_;  // every key asked for, present or not
};

// A config struct's JSON keys listed once, for both directions: `fields(obj, f)` calls
// f(key, obj.member) for each field, e.g.
//   auto fields = [](auto& o, auto&& f) { f("width", o.width); f("heads", o.heads); };
//   OrderedJson j = FieldsToJson(config, fields);   ReadFields(reader, &config, fields);
template <class T, class Fields>
void FieldsToJson(const T& obj, Fields fields, OrderedJson* j) {
  fields(obj, [&](const char* key, const auto& value) { (*j)[key] = value; });
}
template <class T, class Fields>
OrderedJson FieldsToJson(const T& obj, Fields fields) {
  OrderedJson j = OrderedJson::object();
  FieldsToJson(obj, fields, &j);
  return j;
}
template <class T, class Fields>
void ReadFields(JsonObjectReader& reader, T* obj, Fields fields) {
  fields(*obj, [&](const char* key, auto& value) { reader.Read(key, &value); });
}

}  // namespace ft
