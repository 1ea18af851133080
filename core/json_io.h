#pragma once
// JSON files through nlohmann::json, with errors that name the file.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace ft {

using Json = nlohmann::json;
// Keys keep insertion order, so written files read in a stable, human order.
using OrderedJson = nlohmann::ordered_json;

// Parses the JSON text of a file from outside (`name` names it in messages). Beyond the
// grammar (RFC 8259; NaN and Infinity are not JSON) it refuses, with an ft::InputError
// "'<name>' is not valid JSON: ...": nesting deeper than kMaxJsonDepth, a key repeated within
// one object (which of the two would count is not defined), and numbers beyond double's range.
constexpr int kMaxJsonDepth = 256;
Json ParseJson(const std::string& text, const std::string& name);
OrderedJson ParseOrderedJson(const std::string& text, const std::string& name);

// Reads and parses a JSON file (ParseJson). Throws ft::IoError if unreadable.
Json ReadJsonFile(const std::filesystem::path& path);

// Writes `value` pretty-printed (2 spaces, trailing newline) atomically.
void WriteJsonFile(const std::filesystem::path& path, const OrderedJson& value);
void WriteJsonFile(const std::filesystem::path& path, const Json& value);

}  // namespace ft
