#include "core/json_reader.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace ft {

JsonObjectReader::JsonObjectReader(const Json& object, std::string where)
    : object_(object), where_(std::move(where)) {
  if (!object_.is_object()) {
    throw InputError(where_ + ": expected a JSON object, got " + object_.dump());
  }
}

std::string JsonObjectReader::FieldName(const char* key) const {
  const bool nested = where_.find(": ") != std::string::npos;
  return where_ + (nested ? "." : ": ") + key;
}

void JsonObjectReader::TypeError(const char* key, const char* expected, const Json& got) const {
  std::string text = got.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  throw InputError(FieldName(key) + ": expected " + expected + ", got " + text);
}

const Json* JsonObjectReader::Find(const char* key) {
  known_.emplace_back(key);
  auto it = object_.find(key);
  if (it == object_.end()) return nullptr;
  used_.emplace_back(key);
  return &*it;
}

bool JsonObjectReader::Has(const char* key) { return Find(key) != nullptr; }

void JsonObjectReader::Read(const char* key, double* out) {
  if (const Json* v = Find(key)) {
    if (!v->is_number()) TypeError(key, "a number", *v);
    *out = v->get<double>();
  }
}

void JsonObjectReader::Read(const char* key, int* out) {
  if (const Json* v = Find(key)) {
    if (!v->is_number_integer()) TypeError(key, "an integer", *v);
    const auto value = v->get<long long>();
    if (value < -2147483647LL || value > 2147483647LL) TypeError(key, "a 32-bit integer", *v);
    *out = static_cast<int>(value);
  }
}

void JsonObjectReader::Read(const char* key, bool* out) {
  if (const Json* v = Find(key)) {
    if (!v->is_boolean()) TypeError(key, "true or false", *v);
    *out = v->get<bool>();
  }
}

void JsonObjectReader::Read(const char* key, std::string* out) {
  if (const Json* v = Find(key)) {
    if (!v->is_string()) TypeError(key, "a string", *v);
    *out = v->get<std::string>();
  }
}

void JsonObjectReader::Read(const char* key, std::vector<std::string>* out) {
  if (const Json* v = Find(key)) {
    if (!v->is_array()) TypeError(key, "an array of strings", *v);
    std::vector<std::string> values;
    for (const auto& e : *v) {
      if (!e.is_string()) TypeError(key, "an array of strings", *v);
      values.push_back(e.get<std::string>());
    }
    *out = std::move(values);
  }
}

void JsonObjectReader::Read(const char* key, std::uint64_t* out) {
  if (const Json* v = Find(key)) {
    if (!v->is_number_unsigned()) TypeError(key, "a non-negative integer", *v);
    *out = v->get<std::uint64_t>();
  }
}

void JsonObjectReader::Read(const char* key, Eigen::Quaterniond* out) {
  if (const Json* v = Find(key)) {
    const char* expected = "a unit quaternion [w, x, y, z]";
    if (!v->is_array() || v->size() != 4) TypeError(key, expected, *v);
    double c[4];
    for (int i = 0; i < 4; ++i) {
      if (!(*v)[i].is_number()) TypeError(key, expected, *v);
      c[i] = (*v)[i].get<double>();
    }
    const Eigen::Quaterniond q(c[0], c[1], c[2], c[3]);
    if (!(std::abs(q.norm() - 1.0) <= 1e-6)) TypeError(key, expected, *v);
    *out = q;
  }
}

void JsonObjectReader::Read(const char* key, Eigen::Vector3d* out) {
  if (const Json* v = Find(key)) {
    if (!v->is_array() || v->size() != 3) TypeError(key, "an array of 3 numbers", *v);
    Eigen::Vector3d value;
    for (int i = 0; i < 3; ++i) {
      if (!(*v)[i].is_number()) TypeError(key, "an array of 3 numbers", *v);
      value[i] = (*v)[i].get<double>();
    }
    *out = value;
  }
}

JsonObjectReader JsonObjectReader::Child(const char* key) {
  static const Json kEmpty = Json::object();
  const Json* v = Find(key);
  if (v == nullptr) return JsonObjectReader(kEmpty, FieldName(key));
  if (!v->is_object()) TypeError(key, "an object", *v);
  return JsonObjectReader(*v, FieldName(key));
}

const Json& JsonObjectReader::Array(const char* key) {
  static const Json kEmpty = Json::array();
  const Json* v = Find(key);
  if (v == nullptr) return kEmpty;
  if (!v->is_array()) TypeError(key, "an array", *v);
  return *v;
}

JsonObjectReader JsonObjectReader::Element(const Json& array, const char* key,
                                           std::size_t i) const {
  const std::string name = FieldName(key) + "[" + std::to_string(i) + "]";
  if (!array[i].is_object())
    throw InputError(name + ": expected an object, got " + array[i].dump());
  return JsonObjectReader(array[i], name);
}

void JsonObjectReader::Finish() const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (std::find(used_.begin(), used_.end(), it.key()) == used_.end()) {
      std::string valid;
      for (const auto& k : known_) valid += (valid.empty() ? "" : ", ") + k;
      throw InputError(FieldName(it.key().c_str()) + ": unknown key (valid: " + valid + ")");
    }
  }
}

}  // namespace ft
