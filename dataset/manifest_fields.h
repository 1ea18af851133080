#pragma once
// Typed looks into the JSON objects of a manifest (dataset.json, a shard's manifest, a scene's
// resume record), for the parsers of dataset/: each throws ft::InputError naming the file and
// the field, "'<file>': <where>.<key> must be <type>", where nlohmann's own errors would name
// neither.
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/json_io.h"

namespace ft::dataset {

// "'<path>'", as the messages quote a file.
std::string QuotedPath(const std::filesystem::path& path);

// Field `key` of `object`, which must satisfy `is` (`type` says what it must be); `path` and
// `where` (the object's place in the file, "splits['train']") name it in errors.
const OrderedJson& RequiredField(const OrderedJson& object, const char* key,
                                 bool (*is)(const OrderedJson&), const char* type,
                                 const std::filesystem::path& path, const std::string& where);
// An integer field in [min, 1e9].
int IntField(const OrderedJson& object, const char* key, const std::filesystem::path& path,
             const std::string& where, int min);
std::uint64_t UnsignedField(const OrderedJson& object, const char* key,
                            const std::filesystem::path& path, const std::string& where);
std::string StringField(const OrderedJson& object, const char* key,
                        const std::filesystem::path& path, const std::string& where);
const OrderedJson& ObjectField(const OrderedJson& object, const char* key,
                               const std::filesystem::path& path, const std::string& where);

}  // namespace ft::dataset
