// A float RGBA image (premultiplied), for renders kept at full precision.
#pragma once

#include <algorithm>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include "image.h"

namespace sepia {

// An allocator whose default construction leaves the element as default-initialisation
// does (a glm vector: unset), so that a renderer's threads can each fill their own rows
// of a new image rather than one thread filling it all first.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <class U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
};

struct ImageRgbaF {
  int width = 0;
  int height = 0;
  // row-major, premultiplied RGBA in [0, 1]
  std::vector<glm::vec4, DefaultInitAllocator<glm::vec4>> px;

  ImageRgbaF() = default;
  ImageRgbaF(int w, int h)
      : width(w), height(h), px(static_cast<size_t>(w) * static_cast<size_t>(h), glm::vec4(0.0f)) {}
  glm::vec4& at(int x, int y) { return px[static_cast<size_t>(y) * width + x]; }
  const glm::vec4& at(int x, int y) const { return px[static_cast<size_t>(y) * width + x]; }
};

// Rounds each channel of clamp(x, 0, 1) * 255 to nearest (half up), and caps colour at
// alpha so that the result is a valid premultiplied pixel.
inline uint32_t to_rgba8(const glm::vec4& px) {
  const glm::vec4 p = glm::clamp(px, 0.0f, 1.0f) * 255.0f + 0.5f;
  const uint32_t a = static_cast<uint32_t>(p.a);
  auto q = [&](float c) { return std::min(a, static_cast<uint32_t>(c)); };
  return pack_rgba8(q(p.r), q(p.g), q(p.b), a);
}
// The same for every pixel.
ImageRgba8 to_rgba8(const ImageRgbaF& img);

// The first and last pixel of each row whose bits are not all zero (a -0.0 counts), lo[y]
// > hi[y] for a row without one: what the float warp skips (the transparent margins).
struct RowSpans {
  std::vector<int> lo, hi;  // one per row
};
// The span of a row of `width` pixels, searched from both ends (only the margins are
// read): lo = width, hi = -1 if the row has no such pixel.
void nonzero_span(const glm::vec4* row, int width, int& lo, int& hi);
// Every row's span, searched in the whole row.
void row_spans(const ImageRgbaF& img, RowSpans& spans);

}  // namespace sepia
