#pragma once
// PNG images through libpng: 8-bit RGB (rows of R, G, B bytes) and 8-bit single-channel
// (grey; instance masks store the instance id as the grey value). Rows are stored top to
// bottom, tightly packed (stride = width * channels bytes). Writes are atomic
// (ft::WriteFileAtomic): a killed run never leaves a half-written PNG under its final name.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace ft {

// An 8-bit image in memory: `channels` is 1 (grey) or 3 (RGB).
struct Image8 {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<std::uint8_t> pixels;  // height * width * channels bytes, row-major, top row first
};

struct PngWriteOptions {
  // zlib level 0 (store) .. 9 (smallest). Level 1 is the fast setting used for frames.
  int compression_level = 6;
  // At levels <= 3 only the "sub" row filter is tried and zlib matches runs only (Z_RLE):
  // about twice as fast to encode, and on rendered frames smaller too; above, libpng's
  // adaptive choice among all filters with zlib's default strategy.
  // The output is deterministic either way (same pixels and options -> same bytes).
};

// Encodes `pixels` (height * width * channels bytes, channels 1 or 3) as PNG bytes.
// Throws ft::InputError on bad dimensions/channels/level and ft::IoError if libpng fails.
std::string EncodePng(const std::uint8_t* pixels, int width, int height, int channels,
                      const PngWriteOptions& options = {});
std::string EncodePng(const Image8& image, const PngWriteOptions& options = {});

// Encodes and writes atomically to `path`. Throws like EncodePng and ft::WriteFileAtomic.
void WritePng(const std::filesystem::path& path, const std::uint8_t* pixels, int width, int height,
              int channels, const PngWriteOptions& options = {});
void WritePng(const std::filesystem::path& path, const Image8& image,
              const PngWriteOptions& options = {});

// Decodes PNG bytes; `where` names the source in error messages. Accepts exactly 8-bit grey
// and 8-bit RGB (what WritePng produces); any other format, or corrupt data, throws
// ft::InputError naming `where`.
Image8 DecodePng(std::string_view bytes, const std::string& where = "<memory>");
// Reads and decodes a PNG file; ft::IoError if it cannot be read.
Image8 ReadPng(const std::filesystem::path& path);

}  // namespace ft
