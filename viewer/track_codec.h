#pragma once
// How the viewer's data scripts hold a future's arrays (docs/generator.md, "The viewer"), as
// bytes for base64:
// - tracks: every x and y clamped to the frame extended by one frame size on every side
//   ([-W, 2W] x [-H, 2H], metrics/clip_window.h, the leaderboard's window), then rounded to a
//   multiple of 2^-shift px and stored as little-endian int16, in the order of tracks.npy;
// - flags (visibility, moving points, query objects' membership): one bit per entry, entry i in
//   bit (i % 8) of byte i / 8, the last byte padded with zeros.
#include <cstddef>
#include <cstdint>
#include <string>

namespace ft::viewer {

// The finest step 2^-shift px (shift at most 6) at which every clamped coordinate of a
// width x height frame fits an int16: 5 (1/32 px) at 256 px, 6 at 128 px and below, 2 at 2048.
int TrackQuantumShift(int width, int height);

// `values` floats (x, y pairs of a [T, Gy, Gx, 2] block) as int16 bytes, 2 per value.
std::string QuantiseTracks(const float* xy, std::size_t values, int width, int height, int shift);

// `n` flags (0 = false, anything else = true) as bits, (n + 7) / 8 bytes.
std::string PackBits(const std::uint8_t* flags, std::size_t n);

}  // namespace ft::viewer
