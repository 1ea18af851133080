#include "core/png.h"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstring>
#include <new>

#include "core/atomic_file.h"
#include "core/error.h"

namespace ft {
namespace {

constexpr png_uint_32 kMaxPngSide = 8192;  // px, width and height of a PNG read
constexpr double kMaxDeflateRatio = 1032;  // deflate's largest expansion: 258 bytes per 2 bits

// libpng reports errors by calling error_fn, which must not return: we record the message and
// longjmp back to the setjmp in the (C-style, destructor-free) function that drove libpng.
struct PngState {
  std::string* out = nullptr;  // write: encoded bytes
  std::string_view in;         // read: source bytes
  std::size_t read_offset = 0;
  bool out_of_memory = false;
  char message[256] = {0};
};

void OnPngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngState*>(png_get_error_ptr(png));
  std::strncpy(state->message, message != nullptr ? message : "unknown libpng error",
               sizeof(state->message) - 1);
  png_longjmp(png, 1);
}

void OnPngWarning(png_structp, png_const_charp) {}

void OnPngWrite(png_structp png, png_bytep data, png_size_t size) {
  auto* state = static_cast<PngState*>(png_get_io_ptr(png));
  if (state->out_of_memory) return;
  try {
    state->out->append(reinterpret_cast<const char*>(data), size);
  } catch (const std::bad_alloc&) {
    state->out_of_memory = true;  // reported after libpng returns; never unwind through C
  }
}

void OnPngFlush(png_structp) {}

void OnPngRead(png_structp png, png_bytep data, png_size_t size) {
  auto* state = static_cast<PngState*>(png_get_io_ptr(png));
  if (state->in.size() - state->read_offset < size) {
    png_error(png, "unexpected end of data");
  }
  std::memcpy(data, state->in.data() + state->read_offset, size);
  state->read_offset += size;
}

// Drives libpng's writer; returns false after a libpng error (message in the state).
// Nothing with a destructor lives in this frame, so longjmp out of libpng is safe.
bool WriteRows(png_structp png, png_infop info, const std::uint8_t* pixels, int width, int height,
               int channels, int level) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, level);
  // fast levels: a single cheap row filter (trying all five per row dominates the cost) and
  // run-length matching, which on rendered frames is both faster and smaller than level 1's
  // hash chains (render_bench BM_PngRgb: 0.63 vs 0.73 ms, 17.9 vs 21.0 KB)
  if (level <= 3) {
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_set_compression_strategy(png, Z_RLE);
  }
  png_write_info(png, info);
  const std::size_t stride = static_cast<std::size_t>(width) * channels;
  for (int y = 0; y < height; ++y) {
    png_write_row(png, const_cast<png_bytep>(pixels + stride * y));
  }
  png_write_end(png, info);
  return true;
}

// Reads the header; returns false after a libpng error.
bool ReadHeader(png_structp png, png_infop info, png_uint_32* width, png_uint_32* height,
                int* bit_depth, int* color_type, int* interlace) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  png_get_IHDR(png, info, width, height, bit_depth, color_type, interlace, nullptr, nullptr);
  return true;
}

// Reads all rows into `rows` (one pointer per row); returns false after a libpng error.
bool ReadRows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

void CheckImageArgs(const char* fn, const std::uint8_t* pixels, int width, int height, int channels,
                    int level) {
  if (width <= 0 || height <= 0 || width > (1 << 20) || height > (1 << 20)) {
    throw InputError(std::string(fn) + ": invalid image size " + std::to_string(width) + "x" +
                     std::to_string(height));
  }
  if (channels != 1 && channels != 3) {
    throw InputError(std::string(fn) + ": channels must be 1 (grey) or 3 (RGB), got " +
                     std::to_string(channels));
  }
  if (level < 0 || level > 9) {
    throw InputError(std::string(fn) + ": compression level must be in 0..9, got " +
                     std::to_string(level));
  }
  if (pixels == nullptr) throw InputError(std::string(fn) + ": null pixel data");
}

}  // namespace

std::string EncodePng(const std::uint8_t* pixels, int width, int height, int channels,
                      const PngWriteOptions& options) {
  CheckImageArgs("ft::EncodePng()", pixels, width, height, channels, options.compression_level);
  std::string out;
  out.reserve(static_cast<std::size_t>(width) * height * channels / 2 + 1024);
  PngState state;
  state.out = &out;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, OnPngError, OnPngWarning);
  if (png == nullptr) throw IoError("ft::EncodePng(): png_create_write_struct failed");
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw IoError("ft::EncodePng(): png_create_info_struct failed");
  }
  png_set_write_fn(png, &state, OnPngWrite, OnPngFlush);
  const bool ok = WriteRows(png, info, pixels, width, height, channels, options.compression_level);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw IoError(std::string("ft::EncodePng(): libpng: ") + state.message);
  if (state.out_of_memory) throw IoError("ft::EncodePng(): out of memory");
  return out;
}

std::string EncodePng(const Image8& image, const PngWriteOptions& options) {
  if (image.pixels.size() !=
      static_cast<std::size_t>(image.width) * image.height * image.channels) {
    throw InputError("ft::EncodePng(): pixel buffer size does not match " +
                     std::to_string(image.width) + "x" + std::to_string(image.height) + "x" +
                     std::to_string(image.channels));
  }
  return EncodePng(image.pixels.data(), image.width, image.height, image.channels, options);
}

void WritePng(const std::filesystem::path& path, const std::uint8_t* pixels, int width, int height,
              int channels, const PngWriteOptions& options) {
  WriteFileAtomic(path, EncodePng(pixels, width, height, channels, options));
}

void WritePng(const std::filesystem::path& path, const Image8& image,
              const PngWriteOptions& options) {
  WriteFileAtomic(path, EncodePng(image, options));
}

Image8 DecodePng(std::string_view bytes, const std::string& where) {
  const std::string fn = "ft::DecodePng(): '" + where + "': ";
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8)) {
    throw InputError(fn + "not a PNG file");
  }
  PngState state;
  state.in = bytes;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, OnPngError, OnPngWarning);
  if (png == nullptr) throw IoError(fn + "png_create_read_struct failed");
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw IoError(fn + "png_create_info_struct failed");
  }
  png_set_read_fn(png, &state, OnPngRead);
  // at most 8192 x 8192 (201 MB as RGB): a header may not make the reader allocate more
  png_set_user_limits(png, kMaxPngSide, kMaxPngSide);

  // header: only 8-bit grey and 8-bit RGB are accepted
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0, interlace = 0;
  if (!ReadHeader(png, info, &width, &height, &bit_depth, &color_type, &interlace)) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(fn + "corrupt PNG: " + state.message);
  }
  int channels = 0;
  if (color_type == PNG_COLOR_TYPE_GRAY) channels = 1;
  if (color_type == PNG_COLOR_TYPE_RGB) channels = 3;
  if (bit_depth != 8 || channels == 0) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(fn + "unsupported PNG format (bit depth " + std::to_string(bit_depth) +
                     ", colour type " + std::to_string(color_type) +
                     "); expected 8-bit grey or 8-bit RGB");
  }

  // deflate expands at most 1032-fold: a header declaring more rows than the file's bytes can
  // hold is refused before the pixel buffer is allocated
  const double raw_bytes = static_cast<double>(height) * (1.0 + double(width) * channels);
  if (raw_bytes > kMaxDeflateRatio * static_cast<double>(bytes.size())) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(fn + "corrupt PNG: its header declares " + std::to_string(width) + "x" +
                     std::to_string(height) + " pixels, more than its " +
                     std::to_string(bytes.size()) + " bytes can hold (truncated file?)");
  }

  // pixels
  Image8 image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.channels = channels;
  image.pixels.resize(static_cast<std::size_t>(width) * height * channels);
  std::vector<png_bytep> rows(height);
  for (png_uint_32 y = 0; y < height; ++y) {
    rows[y] = image.pixels.data() + static_cast<std::size_t>(y) * width * channels;
  }
  const bool ok = ReadRows(png, info, rows.data());
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) throw InputError(fn + "corrupt PNG: " + state.message);
  return image;
}

Image8 ReadPng(const std::filesystem::path& path) {
  return DecodePng(ReadFile(path), path.string());
}

}  // namespace ft
