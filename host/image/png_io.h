// PNG output through libpng.
#pragma once

#include <string>

#include "image.h"

namespace sepia {

// Writes a premultiplied image composited over black, as opaque 8-bit RGB: for
// premultiplied pixels that is the colour channels as they are. Throws std::runtime_error
// naming the path on failure.
void write_png_over_black(const ImageRgba8& img, const std::string& path);

}  // namespace sepia
