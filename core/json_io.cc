#include "core/json_io.h"

#include "core/atomic_file.h"
#include "core/error.h"

namespace ft {

Json ReadJsonFile(const std::filesystem::path& path) {
  const std::string text = ReadFile(path);
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw InputError("ft::ReadJsonFile(): '" + path.string() + "' is not valid JSON: " + e.what());
  }
}

void WriteJsonFile(const std::filesystem::path& path, const OrderedJson& value) {
  WriteFileAtomic(path, value.dump(2) + "\n");
}

void WriteJsonFile(const std::filesystem::path& path, const Json& value) {
  WriteFileAtomic(path, value.dump(2) + "\n");
}

}  // namespace ft
