#include "warp2d.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sepia {
namespace {

template <class Fetch, class Store>
void warp_impl(int sw, int sh, const FrameGeometry& g, int out_w, int out_h, Fetch fetch,
               Store store) {
  if (out_w <= 0 || out_h <= 0) throw std::invalid_argument("warp_to_final: empty output image");
  if (sw != g.sbp_width || sh != g.sbp_height)
    throw std::invalid_argument("warp_to_final: SBP size does not match the frame geometry");
  const double sx = static_cast<double>(g.image_width) / out_w;
  const double sy = static_cast<double>(g.image_height) / out_h;
  for (int y = 0; y < out_h; ++y) {
    for (int x = 0; x < out_w; ++x) {
      const glm::dvec3 b = g.inverse_warp * glm::dvec3((x + 0.5) * sx, (y + 0.5) * sy, 1.0);
      const double fu = std::floor(b.x), fv = std::floor(b.y);
      const int u0 = static_cast<int>(fu), v0 = static_cast<int>(fv);
      if (u0 < -1 || v0 < -1 || u0 >= sw || v0 >= sh) {
        store(x, y, glm::vec4(0.0f));
        continue;
      }
      const float wu = static_cast<float>(b.x - fu), wv = static_cast<float>(b.y - fv);
      auto px = [&](int u, int v) {
        return (u < 0 || v < 0 || u >= sw || v >= sh) ? glm::vec4(0.0f) : fetch(u, v);
      };
      const glm::vec4 top = px(u0, v0) * (1 - wu) + px(u0 + 1, v0) * wu;
      const glm::vec4 bot = px(u0, v0 + 1) * (1 - wu) + px(u0 + 1, v0 + 1) * wu;
      store(x, y, top * (1 - wv) + bot * wv);
    }
  }
}

}  // namespace

ImageRgbaF warp_to_final(const ImageRgbaF& sbp, const FrameGeometry& g, int out_w, int out_h) {
  ImageRgbaF out(out_w, out_h);
  warp_impl(
      sbp.width, sbp.height, g, out_w, out_h, [&](int u, int v) { return sbp.at(u, v); },
      [&](int x, int y, const glm::vec4& c) { out.at(x, y) = c; });
  return out;
}

ImageRgba8 warp_to_final(const ImageRgba8& sbp, const FrameGeometry& g, int out_w, int out_h) {
  ImageRgba8 out(out_w, out_h);
  warp_impl(
      sbp.width, sbp.height, g, out_w, out_h,
      [&](int u, int v) {
        const uint32_t p = sbp.at(u, v);
        return glm::vec4(channel8(p, 0), channel8(p, 1), channel8(p, 2), channel8(p, 3));
      },
      [&](int x, int y, const glm::vec4& c) {
        auto q = [](float f) {
          return static_cast<uint32_t>(std::lround(std::clamp(f, 0.0f, 255.0f)));
        };
        const uint32_t a = q(c.a);
        out.at(x, y) = pack_rgba8(std::min(a, q(c.r)), std::min(a, q(c.g)), std::min(a, q(c.b)), a);
      });
  return out;
}

}  // namespace sepia
