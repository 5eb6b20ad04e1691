#include "image_float.h"

#include <algorithm>
#include <cmath>

namespace sepia {

ImageRgba8 to_rgba8(const ImageRgbaF& img) {
  ImageRgba8 out(img.width, img.height);
  for (size_t i = 0; i < img.px.size(); ++i) {
    // round half up of clamp(x, 0, 1) * 255
    const glm::vec4 p = glm::clamp(img.px[i], 0.0f, 1.0f) * 255.0f + 0.5f;
    const uint32_t a = static_cast<uint32_t>(p.a);
    auto q = [&](float c) { return std::min(a, static_cast<uint32_t>(c)); };
    out.px[i] = pack_rgba8(q(p.r), q(p.g), q(p.b), a);
  }
  return out;
}

ImageRgbaF to_float(const ImageRgba8& img) {
  ImageRgbaF out(img.width, img.height);
  for (size_t i = 0; i < img.px.size(); ++i) {
    const uint32_t p = img.px[i];
    out.px[i] = glm::vec4(channel8(p, 0), channel8(p, 1), channel8(p, 2), channel8(p, 3)) / 255.0f;
  }
  return out;
}

}  // namespace sepia
