// How the viewer's data scripts hold a future's arrays (viewer/track_codec.h): the step for each
// frame size, tracks to half a step inside the window and clamped outside it, little-endian
// int16, and flags as bits in their order.
#include "viewer/track_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/rng.h"

namespace ft::viewer {
namespace {

std::vector<float> Decode(const std::string& bytes, int shift) {
  std::vector<float> out;
  for (std::size_t i = 0; i + 1 < bytes.size(); i += 2) {
    const auto u = static_cast<std::uint16_t>(static_cast<unsigned char>(bytes[i]) |
                                              (static_cast<unsigned char>(bytes[i + 1]) << 8));
    out.push_back(static_cast<float>(static_cast<std::int16_t>(u) * std::ldexp(1.0, -shift)));
  }
  return out;
}

TEST(TrackCodecTest, TheStepIsTheFinestThatFitsTheWindow) {
  EXPECT_EQ(TrackQuantumShift(256, 256), 5);  // [-256, 512]: 512 * 32 = 16384
  EXPECT_EQ(TrackQuantumShift(128, 128), 6);
  EXPECT_EQ(TrackQuantumShift(32, 32), 6);
  EXPECT_EQ(TrackQuantumShift(2048, 2048), 2);
  EXPECT_EQ(TrackQuantumShift(256, 1024), 3);  // the larger side decides
  for (int size : {1, 64, 100, 256, 300, 1000, 2048}) {
    const int shift = TrackQuantumShift(size, size);
    EXPECT_LE(2.0 * size * std::ldexp(1.0, shift), 32767.0) << size;
    EXPECT_TRUE(shift == 6 || 2.0 * size * std::ldexp(1.0, shift + 1) > 32767.0) << size;
  }
}

TEST(TrackCodecTest, TracksRoundTripToHalfAStepAndAreClampedToTheWindow) {
  const int W = 256, H = 128, shift = TrackQuantumShift(W, H);
  Rng rng(7);
  std::vector<float> xy;
  for (int i = 0; i < 2000; ++i) {
    xy.push_back(static_cast<float>(rng.Uniform(-W, 2 * W)));
    xy.push_back(static_cast<float>(rng.Uniform(-H, 2 * H)));
  }
  // far outside, and the pixel centres of the grid exactly
  xy.insert(xy.end(), {1e5f, -1e5f, -3000.0f, 900.0f, 4.0f, 12.0f, 252.5f, 0.0f});
  const std::string bytes = QuantiseTracks(xy.data(), xy.size(), W, H, shift);
  ASSERT_EQ(bytes.size(), xy.size() * 2);
  const std::vector<float> back = Decode(bytes, shift);
  const double half_step = std::ldexp(0.5, -shift);
  for (std::size_t i = 0; i < 4000; ++i) EXPECT_LE(std::fabs(back[i] - xy[i]), half_step) << i;
  const std::size_t k = 4000;
  EXPECT_EQ(back[k], 2.0f * W);  // x clamped to [-W, 2W]
  EXPECT_EQ(back[k + 1], -H);    // y clamped to [-H, 2H]
  EXPECT_EQ(back[k + 2], -W);
  EXPECT_EQ(back[k + 3], 2.0f * H);
  EXPECT_EQ(back[k + 4], 4.0f);  // multiples of the step are exact
  EXPECT_EQ(back[k + 5], 12.0f);
  EXPECT_EQ(back[k + 6], 252.5f);
  // little-endian: -1 px at 1/32 px is -32 = 0xffe0
  const float minus_one[2] = {-1.0f, 1.0f};
  const std::string b = QuantiseTracks(minus_one, 2, 256, 256, 5);
  EXPECT_EQ(static_cast<unsigned char>(b[0]), 0xe0);
  EXPECT_EQ(static_cast<unsigned char>(b[1]), 0xff);
  EXPECT_EQ(static_cast<unsigned char>(b[2]), 0x20);
  EXPECT_EQ(static_cast<unsigned char>(b[3]), 0x00);
}

TEST(TrackCodecTest, FlagsAreBitsLowestFirst) {
  const std::uint8_t flags[10] = {1, 0, 0, 1, 0, 0, 0, 7, 0, 1};
  const std::string bits = PackBits(flags, 10);
  ASSERT_EQ(bits.size(), 2u);
  EXPECT_EQ(static_cast<unsigned char>(bits[0]), 0x89);  // entries 0, 3, 7
  EXPECT_EQ(static_cast<unsigned char>(bits[1]), 0x02);  // entry 9; the padding is zero
  EXPECT_EQ(PackBits(flags, 0), "");
}

}  // namespace
}  // namespace ft::viewer
