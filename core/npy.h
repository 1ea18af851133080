#pragma once
// NumPy .npy files (format 1.0/2.0/3.0 read, 1.0 written): little-endian, C order.
// Supported dtypes: float32 '<f4', float64 '<f8', uint8 '|u1', int32 '<i4' (plus int64 '<i8'
// on read, for integer arrays written by numpy on 64-bit platforms).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ft {

enum class DType { kFloat32, kFloat64, kUInt8, kInt32, kInt64 };

// Bytes per element of `dtype`.
std::size_t DTypeSize(DType dtype);
// NumPy's descr string for `dtype` ("<f4", ...).
const char* DTypeDescr(DType dtype);
// Human name ("float32", ...), used in error messages.
const char* DTypeName(DType dtype);

// A loaded array: raw little-endian bytes in C order.
struct NpyArray {
  DType dtype = DType::kFloat32;
  std::vector<std::int64_t> shape;
  std::vector<std::uint8_t> bytes;

  std::int64_t NumElements() const;
  // Typed view of the data; throws ft::InputError if T does not match dtype.
  template <typename T>
  const T* Data() const;
  template <typename T>
  T* MutableData();
};

// Limits applied when reading untrusted files.
struct NpyReadLimits {
  std::int64_t max_elements = std::int64_t{1} << 33;  // 8 G elements
  int max_dims = 16;
};

// Serialises an array to .npy bytes (format 1.0, header padded to 64 bytes).
std::string EncodeNpy(DType dtype, const std::vector<std::int64_t>& shape, const void* data);

// Writes an array atomically. `data` holds prod(shape) elements of `dtype`.
void WriteNpy(const std::filesystem::path& path, DType dtype,
              const std::vector<std::int64_t>& shape, const void* data);

// Typed conveniences.
void WriteNpy(const std::filesystem::path& path, const std::vector<std::int64_t>& shape,
              const std::vector<float>& data);
void WriteNpy(const std::filesystem::path& path, const std::vector<std::int64_t>& shape,
              const std::vector<std::uint8_t>& data);

// Parses .npy bytes. `name` is used in error messages (usually the file path).
// Validates magic, version, header syntax, dtype, fortran_order, shape and that the payload
// size matches exactly. Throws ft::InputError naming `name` and what was expected.
NpyArray DecodeNpy(const std::string& bytes, const std::string& name,
                   const NpyReadLimits& limits = {});

// Reads and decodes a file (ft::IoError if it cannot be read, ft::InputError if malformed).
NpyArray ReadNpy(const std::filesystem::path& path, const NpyReadLimits& limits = {});

// Shape as "[2, 3, 4]".
std::string ShapeToString(const std::vector<std::int64_t>& shape);
// The C-order index of element `flat` of an array of `shape`, as "[0, 2, 1]".
std::string FlatIndexToString(std::int64_t flat, const std::vector<std::int64_t>& shape);

}  // namespace ft
