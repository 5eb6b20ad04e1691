#include "image_float.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace sepia {

ImageRgba8 to_rgba8(const ImageRgbaF& img) {
  ImageRgba8 out(img.width, img.height);
  for (size_t i = 0; i < img.px.size(); ++i) out.px[i] = to_rgba8(img.px[i]);
  return out;
}

void nonzero_span(const glm::vec4* row, int width, int& lo, int& hi) {
  const auto zero = [&](int x) {
    uint64_t w[2];
    std::memcpy(w, &row[x], sizeof w);
    return (w[0] | w[1]) == 0;
  };
  int b = 0, e = width - 1;
  while (b < width && zero(b)) ++b;
  if (b == width) {
    lo = width, hi = -1;
    return;
  }
  while (zero(e)) --e;
  lo = b, hi = e;
}

void row_spans(const ImageRgbaF& img, RowSpans& spans) {
  spans.lo.resize(static_cast<size_t>(img.height));
  spans.hi.resize(static_cast<size_t>(img.height));
  for (int v = 0; v < img.height; ++v)
    nonzero_span(img.px.data() + static_cast<size_t>(v) * img.width, img.width, spans.lo[v],
                 spans.hi[v]);
}

}  // namespace sepia
