#pragma once
// NumPy .npz archives (what numpy.savez_compressed writes and numpy.load reads): a zip file
// whose members are .npy files named "<key>.npy", here deflate-compressed through minizip.
// Written under a temporary sibling name and renamed into place by Finish(), so a failed
// write never leaves a half-written archive under its final name. The bytes depend only on
// the members (fixed timestamps).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/npy.h"

namespace ft::generator {

class NpzWriter {
 public:
  // Opens `path`'s temporary sibling; ft::IoError when it cannot be created.
  explicit NpzWriter(std::filesystem::path path);
  ~NpzWriter();  // removes the temporary file unless Finish() succeeded
  NpzWriter(const NpzWriter&) = delete;
  NpzWriter& operator=(const NpzWriter&) = delete;

  // Adds the array `key` (member "<key>.npy"): prod(shape) elements of `dtype` at `data`.
  void Add(const std::string& key, DType dtype, const std::vector<std::int64_t>& shape,
           const void* data);
  // Adds a NumPy bool array ('|b1'): one byte per element, 0 or 1.
  void AddBool(const std::string& key, const std::vector<std::int64_t>& shape,
               const std::vector<std::uint8_t>& data);
  // Closes the archive and renames it to its final path. ft::IoError on failure.
  void Finish();

 private:
  void AddMember(const std::string& name, const std::string& bytes);

  std::filesystem::path path_, temp_;
  void* zip_ = nullptr;  // minizip's zipFile
  bool finished_ = false;
};

}  // namespace ft::generator
