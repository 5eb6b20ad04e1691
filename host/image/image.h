// Plain image value types shared by every layer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sepia {

// Premultiplied RGBA, 8 bits a channel, packed R in the low byte (so a uint32 read from
// RGBA bytes in memory on a little-endian host), which is also the RTL's bus order:
// channel c at bits [8c+7:8c], c = 0 R, 1 G, 2 B, 3 A.
struct ImageRgba8 {
  int width = 0;
  int height = 0;
  std::vector<uint32_t> px;  // row-major, width * height

  ImageRgba8() = default;
  ImageRgba8(int w, int h, uint32_t fill = 0)
      : width(w), height(h), px(static_cast<size_t>(w) * static_cast<size_t>(h), fill) {}
  uint32_t& at(int x, int y) { return px[static_cast<size_t>(y) * width + x]; }
  uint32_t at(int x, int y) const { return px[static_cast<size_t>(y) * width + x]; }
};

constexpr uint32_t pack_rgba8(uint32_t r, uint32_t g, uint32_t b, uint32_t a) {
  return (r & 0xffu) | ((g & 0xffu) << 8) | ((b & 0xffu) << 16) | ((a & 0xffu) << 24);
}
constexpr uint32_t channel8(uint32_t p, int c) { return (p >> (8 * c)) & 0xffu; }

}  // namespace sepia
