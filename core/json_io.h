#pragma once
// JSON files through nlohmann::json, with errors that name the file.
#include <filesystem>
#include <nlohmann/json.hpp>

namespace ft {

using Json = nlohmann::json;
// Keys keep insertion order, so written files read in a stable, human order.
using OrderedJson = nlohmann::ordered_json;

// Parses a JSON file. Throws ft::IoError if unreadable, ft::InputError (naming the file and
// the parser's position) if malformed.
Json ReadJsonFile(const std::filesystem::path& path);

// Writes `value` pretty-printed (2 spaces, trailing newline) atomically.
void WriteJsonFile(const std::filesystem::path& path, const OrderedJson& value);
void WriteJsonFile(const std::filesystem::path& path, const Json& value);

}  // namespace ft
