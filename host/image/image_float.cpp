#include "image_float.h"

#include <algorithm>
#include <cmath>

namespace sepia {

ImageRgba8 to_rgba8(const ImageRgbaF& img) {
  ImageRgba8 out(img.width, img.height);
  for (size_t i = 0; i < img.px.size(); ++i) out.px[i] = to_rgba8(img.px[i]);
  return out;
}

}  // namespace sepia
