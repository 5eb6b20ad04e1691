// A float RGBA image (premultiplied), for renders kept at full precision.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "image.h"

namespace sepia {

struct ImageRgbaF {
  int width = 0;
  int height = 0;
  std::vector<glm::vec4> px;  // row-major, premultiplied RGBA in [0, 1]

  ImageRgbaF() = default;
  ImageRgbaF(int w, int h)
      : width(w), height(h), px(static_cast<size_t>(w) * static_cast<size_t>(h), glm::vec4(0.0f)) {}
  glm::vec4& at(int x, int y) { return px[static_cast<size_t>(y) * width + x]; }
  const glm::vec4& at(int x, int y) const { return px[static_cast<size_t>(y) * width + x]; }
};

// Rounds each channel of clamp(x, 0, 1) * 255 to nearest, and caps colour at alpha so the
// result is a valid premultiplied pixel.
ImageRgba8 to_rgba8(const ImageRgbaF& img);
ImageRgbaF to_float(const ImageRgba8& img);

}  // namespace sepia
