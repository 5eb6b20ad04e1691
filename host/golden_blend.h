// The bit-exact golden model of the Sepia-2 board's pixel arithmetic.
//
// Every rounding the hardware does is defined here, once; rtl/ matches it bit for bit and
// the tests prove it. Pixels are premultiplied RGBA with a channel width W (8 by default);
// M = 2^W - 1 stands for 1.0.
#pragma once

#include <cstdint>

namespace sepia::golden {

// a * b / M rounded to nearest, exact for all a, b in [0, M] and W in [1, 16]:
// t = a*b + 2^(W-1);  result = (t + (t >> W)) >> W.  For W = 8 this is pixman's MUL_UN8.
constexpr uint32_t mul_round(uint32_t a, uint32_t b, unsigned width) {
  const uint32_t t = a * b + (1u << (width - 1));
  return (t + (t >> width)) >> width;
}

constexpr uint32_t channel_max(unsigned width) { return (1u << width) - 1u; }

// Saturating add, as pixman's ADD_UN8 and the RTL's adder.
constexpr uint32_t add_sat(uint32_t a, uint32_t b, unsigned width) {
  const uint32_t s = a + b;
  return s > channel_max(width) ? channel_max(width) : s;
}

// A pixel of any width up to 16, packed as the RTL bus: channel c (0 R, 1 G, 2 B, 3 A)
// at bits [W*c + W-1 : W*c] of a 64-bit word.
constexpr uint32_t channel(uint64_t p, int c, unsigned width) {
  return static_cast<uint32_t>(p >> (width * static_cast<unsigned>(c))) & channel_max(width);
}
constexpr uint64_t pack(uint32_t r, uint32_t g, uint32_t b, uint32_t a, unsigned width) {
  return static_cast<uint64_t>(r) | (static_cast<uint64_t>(g) << width) |
         (static_cast<uint64_t>(b) << (2 * width)) | (static_cast<uint64_t>(a) << (3 * width));
}

// Front-to-back "over" (VolumePro's compositing operator on premultiplied colours):
// out = front + back * (1 - front.a), per channel, alpha included.
constexpr uint64_t over(uint64_t front, uint64_t back, unsigned width) {
  const uint32_t inv_a = channel_max(width) - channel(front, 3, width);
  uint64_t out = 0;
  for (int c = 0; c < 4; ++c) {
    const uint32_t v =
        add_sat(channel(front, c, width), mul_round(channel(back, c, width), inv_a, width), width);
    out |= static_cast<uint64_t>(v) << (width * static_cast<unsigned>(c));
  }
  return out;
}

// The 8-bit special case, on the packed uint32 pixels of ImageRgba8.
constexpr uint32_t over8(uint32_t front, uint32_t back) {
  return static_cast<uint32_t>(over(front, back, 8));
}

}  // namespace sepia::golden
