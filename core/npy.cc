#include "core/npy.h"

#include <cctype>
#include <cstring>
#include <limits>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace ft {
namespace {

static_assert(sizeof(float) == 4 && sizeof(double) == 8, "IEEE types expected");

constexpr char kMagic[] = "\x93NUMPY";

bool HostIsLittleEndian() {
  const std::uint16_t one = 1;
  std::uint8_t first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

[[noreturn]] void Fail(const std::string& name, const std::string& what) {
  throw InputError("ft::ReadNpy(): '" + name + "': " + what);
}

// A tiny parser for the header dict, e.g. {'descr': '<f4', 'fortran_order': False, 'shape': (2, 3),
// }
class HeaderParser {
 public:
  HeaderParser(const std::string& text, const std::string& name) : s_(text), name_(name) {}

  void Parse(std::string* descr, bool* fortran, std::vector<std::int64_t>* shape) {
    bool have_descr = false, have_fortran = false, have_shape = false;
    Skip();
    Expect('{');
    while (true) {
      Skip();
      if (Peek() == '}') {
        ++i_;
        break;
      }
      const std::string key = ParseString();
      Skip();
      Expect(':');
      Skip();
      if (key == "descr") {
        *descr = ParseString();
        have_descr = true;
      } else if (key == "fortran_order") {
        *fortran = ParseBool();
        have_fortran = true;
      } else if (key == "shape") {
        *shape = ParseTuple();
        have_shape = true;
      } else {
        Fail(name_, "unexpected header key '" + key + "'");
      }
      Skip();
      if (Peek() == ',') ++i_;
    }
    if (!have_descr || !have_fortran || !have_shape) {
      Fail(name_, "header lacks one of 'descr', 'fortran_order', 'shape'");
    }
  }

 private:
  char Peek() const {
    if (i_ >= s_.size()) Fail(name_, "truncated header");
    return s_[i_];
  }
  void Skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void Expect(char c) {
    if (Peek() != c) Fail(name_, std::string("malformed header: expected '") + c + "'");
    ++i_;
  }
  std::string ParseString() {
    const char quote = Peek();
    if (quote != '\'' && quote != '"') Fail(name_, "malformed header: expected a string");
    ++i_;
    const std::size_t end = s_.find(quote, i_);
    if (end == std::string::npos) Fail(name_, "malformed header: unterminated string");
    std::string out = s_.substr(i_, end - i_);
    i_ = end + 1;
    return out;
  }
  bool ParseBool() {
    if (s_.compare(i_, 4, "True") == 0) {
      i_ += 4;
      return true;
    }
    if (s_.compare(i_, 5, "False") == 0) {
      i_ += 5;
      return false;
    }
    Fail(name_, "malformed header: fortran_order must be True or False");
  }
  std::vector<std::int64_t> ParseTuple() {
    std::vector<std::int64_t> dims;
    Expect('(');
    while (true) {
      Skip();
      if (Peek() == ')') {
        ++i_;
        break;
      }
      if (!std::isdigit(static_cast<unsigned char>(Peek()))) {
        Fail(name_, "malformed header: shape must be a tuple of non-negative integers");
      }
      std::int64_t v = 0;
      while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) {
        if (v > (std::numeric_limits<std::int64_t>::max() - 9) / 10) {
          Fail(name_, "shape dimension too large");
        }
        v = v * 10 + (s_[i_] - '0');
        ++i_;
      }
      dims.push_back(v);
      Skip();
      if (Peek() == ',') ++i_;
    }
    return dims;
  }

  const std::string& s_;
  const std::string& name_;
  std::size_t i_ = 0;
};

}  // namespace

std::size_t DTypeSize(DType dtype) {
  switch (dtype) {
    case DType::kFloat32:
      return 4;
    case DType::kFloat64:
      return 8;
    case DType::kUInt8:
      return 1;
    case DType::kInt32:
      return 4;
    case DType::kInt64:
      return 8;
  }
  FT_CHECK(false);
}

const char* DTypeDescr(DType dtype) {
  switch (dtype) {
    case DType::kFloat32:
      return "<f4";
    case DType::kFloat64:
      return "<f8";
    case DType::kUInt8:
      return "|u1";
    case DType::kInt32:
      return "<i4";
    case DType::kInt64:
      return "<i8";
  }
  FT_CHECK(false);
}

const char* DTypeName(DType dtype) {
  switch (dtype) {
    case DType::kFloat32:
      return "float32";
    case DType::kFloat64:
      return "float64";
    case DType::kUInt8:
      return "uint8";
    case DType::kInt32:
      return "int32";
    case DType::kInt64:
      return "int64";
  }
  FT_CHECK(false);
}

std::int64_t NpyArray::NumElements() const {
  std::int64_t n = 1;
  for (auto d : shape) n *= d;
  return n;
}

namespace {
template <typename T>
DType DTypeOf();
template <>
DType DTypeOf<float>() {
  return DType::kFloat32;
}
template <>
DType DTypeOf<double>() {
  return DType::kFloat64;
}
template <>
DType DTypeOf<std::uint8_t>() {
  return DType::kUInt8;
}
template <>
DType DTypeOf<std::int32_t>() {
  return DType::kInt32;
}
template <>
DType DTypeOf<std::int64_t>() {
  return DType::kInt64;
}
}  // namespace

template <typename T>
const T* NpyArray::Data() const {
  if (dtype != DTypeOf<T>()) {
    throw InputError(std::string("ft::NpyArray::Data(): array is ") + DTypeName(dtype) +
                     ", expected " + DTypeName(DTypeOf<T>()));
  }
  return reinterpret_cast<const T*>(bytes.data());
}

template <typename T>
T* NpyArray::MutableData() {
  return const_cast<T*>(static_cast<const NpyArray*>(this)->Data<T>());
}

template const float* NpyArray::Data<float>() const;
template const double* NpyArray::Data<double>() const;
template const std::uint8_t* NpyArray::Data<std::uint8_t>() const;
template const std::int32_t* NpyArray::Data<std::int32_t>() const;
template const std::int64_t* NpyArray::Data<std::int64_t>() const;
template float* NpyArray::MutableData<float>();
template double* NpyArray::MutableData<double>();
template std::uint8_t* NpyArray::MutableData<std::uint8_t>();
template std::int32_t* NpyArray::MutableData<std::int32_t>();
template std::int64_t* NpyArray::MutableData<std::int64_t>();

std::string ShapeToString(const std::vector<std::int64_t>& shape) {
  std::ostringstream os;
  os << "[";
  for (std::size_t i = 0; i < shape.size(); ++i) os << (i ? ", " : "") << shape[i];
  os << "]";
  return os.str();
}

namespace {

// The .npy header of an array (magic, version, length, dictionary, padding) and, in
// `payload`, the byte size of its data.
std::string NpyHeader(DType dtype, const std::vector<std::int64_t>& shape, std::size_t* payload) {
  FT_CHECK_MSG(HostIsLittleEndian(), "big-endian hosts are not supported");
  std::ostringstream dict;
  dict << "{'descr': '" << DTypeDescr(dtype) << "', 'fortran_order': False, 'shape': (";
  std::int64_t n = 1;
  for (std::size_t i = 0; i < shape.size(); ++i) {
    FT_CHECK(shape[i] >= 0);
    dict << shape[i] << (shape.size() == 1 ? "," : (i + 1 < shape.size() ? ", " : ""));
    n *= shape[i];
  }
  dict << "), }";
  std::string header = dict.str();
  // magic(6) + version(2) + len(2) + header + '\n' padded to a multiple of 64
  const std::size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header.push_back('\n');
  FT_CHECK(header.size() <= 65535);

  std::string out;
  *payload = static_cast<std::size_t>(n) * DTypeSize(dtype);
  out.append(kMagic, 6);
  out.push_back('\x01');
  out.push_back('\x00');
  out.push_back(static_cast<char>(header.size() & 0xff));
  out.push_back(static_cast<char>(header.size() >> 8));
  out += header;
  return out;
}

}  // namespace

std::string EncodeNpy(DType dtype, const std::vector<std::int64_t>& shape, const void* data) {
  std::size_t payload = 0;
  std::string out = NpyHeader(dtype, shape, &payload);
  out.append(static_cast<const char*>(data), payload);
  return out;
}

void WriteNpy(const std::filesystem::path& path, DType dtype,
              const std::vector<std::int64_t>& shape, const void* data) {
  // header and data are written one after the other: no copy of the (large) data
  std::size_t payload = 0;
  const std::string header = NpyHeader(dtype, shape, &payload);
  WriteFileAtomic(path, {header, std::string_view(static_cast<const char*>(data), payload)});
}

void WriteNpy(const std::filesystem::path& path, const std::vector<std::int64_t>& shape,
              const std::vector<float>& data) {
  std::int64_t n = 1;
  for (auto d : shape) n *= d;
  FT_CHECK_MSG(static_cast<std::int64_t>(data.size()) == n,
               path << ": " << data.size() << " values for shape " << ShapeToString(shape));
  WriteNpy(path, DType::kFloat32, shape, data.data());
}

void WriteNpy(const std::filesystem::path& path, const std::vector<std::int64_t>& shape,
              const std::vector<std::uint8_t>& data) {
  std::int64_t n = 1;
  for (auto d : shape) n *= d;
  FT_CHECK_MSG(static_cast<std::int64_t>(data.size()) == n,
               path << ": " << data.size() << " values for shape " << ShapeToString(shape));
  WriteNpy(path, DType::kUInt8, shape, data.data());
}

NpyArray DecodeNpy(const std::string& bytes, const std::string& name, const NpyReadLimits& limits) {
  if (!HostIsLittleEndian()) Fail(name, "big-endian hosts are not supported");
  if (bytes.size() < 10 || bytes.compare(0, 6, kMagic, 6) != 0) {
    Fail(name, "not a .npy file (bad magic)");
  }
  const int major = static_cast<unsigned char>(bytes[6]);
  std::size_t header_len = 0, offset = 0;
  if (major == 1) {
    header_len = static_cast<unsigned char>(bytes[8]) |
                 (static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8);
    offset = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) Fail(name, "truncated header");
    for (int i = 0; i < 4; ++i) {
      header_len |= static_cast<std::size_t>(static_cast<unsigned char>(bytes[8 + i])) << (8 * i);
    }
    offset = 12;
  } else {
    Fail(name, "unsupported .npy version " + std::to_string(major));
  }
  if (header_len > 1 << 20 || offset + header_len > bytes.size()) {
    Fail(name, "truncated header");
  }
  const std::string header = bytes.substr(offset, header_len);
  std::string descr;
  bool fortran = false;
  NpyArray array;
  HeaderParser(header, name).Parse(&descr, &fortran, &array.shape);
  if (fortran) Fail(name, "fortran_order arrays are not supported (expected C order)");

  if (descr == "<f4")
    array.dtype = DType::kFloat32;
  else if (descr == "<f8")
    array.dtype = DType::kFloat64;
  else if (descr == "|u1" || descr == "<u1")
    array.dtype = DType::kUInt8;
  else if (descr == "<i4")
    array.dtype = DType::kInt32;
  else if (descr == "<i8")
    array.dtype = DType::kInt64;
  else
    Fail(name, "unsupported dtype '" + descr +
                   "' (expected float32, float64, uint8, int32 or int64, little-endian)");

  if (static_cast<int>(array.shape.size()) > limits.max_dims) {
    Fail(name, "too many dimensions (" + std::to_string(array.shape.size()) + ")");
  }
  std::int64_t n = 1;
  for (auto d : array.shape) {
    if (d != 0 && n > limits.max_elements / d) {
      Fail(name, "shape " + ShapeToString(array.shape) + " exceeds the limit of " +
                     std::to_string(limits.max_elements) + " elements");
    }
    n *= d;
  }
  if (n > limits.max_elements) {
    Fail(name, "shape " + ShapeToString(array.shape) + " exceeds the element limit");
  }
  const std::size_t payload = static_cast<std::size_t>(n) * DTypeSize(array.dtype);
  const std::size_t data_offset = offset + header_len;
  if (bytes.size() - data_offset != payload) {
    Fail(name, "payload is " + std::to_string(bytes.size() - data_offset) + " bytes, expected " +
                   std::to_string(payload) + " for " + DTypeName(array.dtype) + " shape " +
                   ShapeToString(array.shape) + " (truncated or padded file)");
  }
  array.bytes.assign(bytes.begin() + static_cast<std::ptrdiff_t>(data_offset), bytes.end());
  return array;
}

NpyArray ReadNpy(const std::filesystem::path& path, const NpyReadLimits& limits) {
  return DecodeNpy(ReadFile(path), path.string(), limits);
}

std::string FlatIndexToString(std::int64_t flat, const std::vector<std::int64_t>& shape) {
  std::vector<std::int64_t> index(shape.size());
  for (std::size_t d = shape.size(); d-- > 0;) {
    index[d] = flat % shape[d];
    flat /= shape[d];
  }
  return ShapeToString(index);
}

}  // namespace ft
