#include "dataset/manifest_fields.h"

#include "core/error.h"

namespace ft::dataset {
namespace fs = std::filesystem;

std::string QuotedPath(const fs::path& path) { return "'" + path.string() + "'"; }

const OrderedJson& RequiredField(const OrderedJson& object, const char* key,
                                 bool (*is)(const OrderedJson&), const char* type,
                                 const fs::path& path, const std::string& where) {
  if (!object.is_object() || !object.contains(key) || !is(object[key])) {
    throw InputError(QuotedPath(path) + ": " + where + "." + key + " must be " + type);
  }
  return object[key];
}

int IntField(const OrderedJson& object, const char* key, const fs::path& path,
             const std::string& where, int min) {
  const OrderedJson& v = RequiredField(
      object, key, [](const OrderedJson& j) { return j.is_number_integer(); }, "an integer", path,
      where);
  const long long x = v.get<long long>();
  if (x < min || x > 1000000000) {
    throw InputError(QuotedPath(path) + ": " + where + "." + key + " = " + std::to_string(x) +
                     " is out of range (expected " + std::to_string(min) + " .. 1e9)");
  }
  return static_cast<int>(x);
}

std::uint64_t UnsignedField(const OrderedJson& object, const char* key, const fs::path& path,
                            const std::string& where) {
  return RequiredField(
             object, key, [](const OrderedJson& j) { return j.is_number_unsigned(); },
             "an unsigned integer", path, where)
      .get<std::uint64_t>();
}

std::string StringField(const OrderedJson& object, const char* key, const fs::path& path,
                        const std::string& where) {
  return RequiredField(
             object, key, [](const OrderedJson& j) { return j.is_string(); }, "a string", path,
             where)
      .get<std::string>();
}

const OrderedJson& ObjectField(const OrderedJson& object, const char* key, const fs::path& path,
                               const std::string& where) {
  return RequiredField(
      object, key, [](const OrderedJson& j) { return j.is_object(); }, "an object", path, where);
}

}  // namespace ft::dataset
