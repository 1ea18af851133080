#include "core/json_io.h"

#include <set>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

namespace ft {

namespace {

template <typename JsonT>
JsonT ParseChecked(const std::string& text, const std::string& name) {
  const auto fail = [&](const std::string& why) -> InputError {
    return InputError("'" + name + "' is not valid JSON: " + why);
  };
  // per open container, the keys seen so far (an array holds none)
  std::vector<std::set<std::string>> open;
  const auto check = [&](int, nlohmann::detail::parse_event_t event, JsonT& parsed) {
    using Event = nlohmann::detail::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        if (static_cast<int>(open.size()) >= kMaxJsonDepth) {
          throw fail("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        }
        open.emplace_back();
        break;
      case Event::object_end:
      case Event::array_end:
        open.pop_back();
        break;
      case Event::key:
        if (!open.empty() && !open.back().insert(parsed.template get<std::string>()).second) {
          throw fail("the key \"" + parsed.template get<std::string>() +
                     "\" appears twice in one object");
        }
        break;
      case Event::value:
        break;
    }
    return true;
  };
  try {
    return JsonT::parse(text, check);
  } catch (const nlohmann::json::exception& e) {  // syntax, and numbers out of range
    throw fail(e.what());
  }
}

}  // namespace

Json ParseJson(const std::string& text, const std::string& name) {
  return ParseChecked<Json>(text, name);
}

OrderedJson ParseOrderedJson(const std::string& text, const std::string& name) {
  return ParseChecked<OrderedJson>(text, name);
}

Json ReadJsonFile(const std::filesystem::path& path) {
  return ParseJson(ReadFile(path), path.string());
}

void WriteJsonFile(const std::filesystem::path& path, const OrderedJson& value) {
  WriteFileAtomic(path, value.dump(2) + "\n");
}

void WriteJsonFile(const std::filesystem::path& path, const Json& value) {
  WriteFileAtomic(path, value.dump(2) + "\n");
}

}  // namespace ft
