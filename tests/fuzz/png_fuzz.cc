// The PNG reader (core/png.h) behind every image the tools read: frames, masks, image.png.
#include "core/png.h"
#include "tests/fuzz/fuzz_target.h"

FT_FUZZ_TARGET(png) {
  ft::fuzz::ExpectRefusal([&] {
    const ft::Image8 image = ft::DecodePng(ft::fuzz::AsText(data, size), "fuzz.png");
    // a decoded image must hold exactly width * height * channels bytes
    if (image.pixels.size() !=
        static_cast<std::size_t>(image.width) * image.height * image.channels) {
      std::abort();
    }
  });
}
