// Tests of core/png.cc (registered from tests/render/CMakeLists.txt).
#include "core/png.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <png.h>

#include <filesystem>
#include <random>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "tests/support/temp_tree.h"

namespace ft {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;

Image8 RandomImage(int w, int h, int channels, unsigned seed) {
  Image8 im;
  im.width = w;
  im.height = h;
  im.channels = channels;
  im.pixels.resize(static_cast<std::size_t>(w) * h * channels);
  std::mt19937 rng(seed);
  for (auto& p : im.pixels) p = static_cast<std::uint8_t>(rng() & 0xff);
  return im;
}

TEST(Png, RoundTripsRgbAndGreyAtEveryLevel) {
  for (int channels : {1, 3}) {
    const Image8 in = RandomImage(37, 19, channels, 7 + channels);
    for (int level = 0; level <= 9; ++level) {
      const Image8 out = DecodePng(EncodePng(in, {level}));
      EXPECT_EQ(out.width, in.width);
      EXPECT_EQ(out.height, in.height);
      EXPECT_EQ(out.channels, channels);
      EXPECT_EQ(out.pixels, in.pixels) << "channels " << channels << " level " << level;
    }
  }
}

TEST(Png, EncodingIsDeterministic) {
  const Image8 in = RandomImage(64, 64, 3, 1);
  EXPECT_EQ(EncodePng(in, {1}), EncodePng(in, {1}));
  EXPECT_EQ(EncodePng(in, {6}), EncodePng(in, {6}));
}

TEST(Png, HigherLevelsAreNotLargerOnSmoothImages) {
  Image8 in;
  in.width = in.height = 128;
  in.channels = 3;
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      in.pixels.insert(in.pixels.end(), {static_cast<std::uint8_t>(x), static_cast<std::uint8_t>(y),
                                         static_cast<std::uint8_t>((x + y) / 2)});
    }
  }
  EXPECT_LE(EncodePng(in, {9}).size(), EncodePng(in, {1}).size());
  EXPECT_LT(EncodePng(in, {1}).size(), EncodePng(in, {0}).size());
}

TEST(Png, WritesAtomicallyAndReadsBack) {
  const test_support::TempDir tmp("png_atomic");
  const fs::path& dir = tmp.path();
  const Image8 mask = RandomImage(16, 8, 1, 3);
  WritePng(dir / "mask.png", mask, {1});
  EXPECT_EQ(ReadPng(dir / "mask.png").pixels, mask.pixels);
  // only the final file remains, no temporary sibling
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(e.path().filename(), "mask.png");
  }
  EXPECT_EQ(files, 1);
}

TEST(Png, WriteToMissingFolderIsAnIoError) {
  const Image8 im = RandomImage(4, 4, 3, 1);
  EXPECT_THROW(WritePng("/nonexistent/folder/x.png", im), IoError);
}

TEST(Png, RejectsBadArguments) {
  const Image8 im = RandomImage(4, 4, 3, 1);
  EXPECT_THAT([&] { EncodePng(im.pixels.data(), 4, 4, 2); },
              ThrowsMessage<InputError>(HasSubstr("channels must be 1 (grey) or 3 (RGB)")));
  EXPECT_THAT([&] { EncodePng(im.pixels.data(), 0, 4, 3); },
              ThrowsMessage<InputError>(HasSubstr("invalid image size")));
  EXPECT_THAT([&] { EncodePng(im, {10}); },
              ThrowsMessage<InputError>(HasSubstr("compression level must be in 0..9")));
  Image8 wrong = im;
  wrong.pixels.pop_back();
  EXPECT_THAT([&] { EncodePng(wrong); },
              ThrowsMessage<InputError>(HasSubstr("pixel buffer size does not match")));
}

TEST(Png, RejectsCorruptAndForeignData) {
  EXPECT_THAT([] { DecodePng("not a png at all", "x.png"); },
              ThrowsMessage<InputError>(HasSubstr("'x.png': not a PNG file")));
  std::string bytes = EncodePng(RandomImage(32, 32, 3, 5), {1});
  bytes.resize(bytes.size() / 2);  // truncated
  EXPECT_THAT([&] { DecodePng(bytes, "cut.png"); },
              ThrowsMessage<InputError>(HasSubstr("'cut.png': corrupt PNG")));
}

// Headers declaring far more pixels than the file holds (a 69-byte file declaring 60000 x 60000
// RGB took seconds and 10 GB before): refused before the pixel buffer is allocated.
TEST(Png, RejectsHeadersDeclaringMorePixelsThanTheFileHolds) {
  const fs::path dir = fs::path(FT_SOURCE_DIR) / "tests" / "fuzz" / "regressions" / "png";
  // a side over 8192 px: libpng's own check of the header
  EXPECT_THAT([&] { ReadPng(dir / "declares-60000x60000-rgb.png"); },
              ThrowsMessage<InputError>(HasSubstr("corrupt PNG: Invalid IHDR data")));
  EXPECT_THAT(
      [&] { ReadPng(dir / "declares-8000x8000-grey-in-103-bytes.png"); },
      ThrowsMessage<InputError>(HasSubstr("declares 8000x8000 pixels, more than its 103 bytes")));
  // a real image compressed as far as deflate goes still reads: 2048 x 2048 of one grey
  const Image8 flat{2048, 2048, 1, std::vector<std::uint8_t>(2048 * 2048, 7)};
  EXPECT_EQ(DecodePng(EncodePng(flat, {9}), "flat.png").pixels, flat.pixels);
}

// A 16-bit grey PNG written straight with libpng: valid PNG, but not a format we accept.
TEST(Png, RejectsOtherPixelFormats) {
  const test_support::TempDir tmp("png_grey16");
  const fs::path& dir = tmp.path();
  const fs::path path = dir / "grey16.png";
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, 2, 2, 16, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_byte row[4] = {1, 2, 3, 4};
  png_write_row(png, row);
  png_write_row(png, row);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
  EXPECT_THAT([&] { ReadPng(path); },
              ThrowsMessage<InputError>(HasSubstr("expected 8-bit grey or 8-bit RGB")));
}

}  // namespace
}  // namespace ft
