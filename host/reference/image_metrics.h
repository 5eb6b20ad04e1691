// Distances between two images of the same size.
#pragma once

#include "image.h"

namespace sepia {

// PSNR in dB over the R, G, B channels of premultiplied pixels (= the image over black),
// peak 255; identical images give +infinity. Throws std::invalid_argument on a size
// mismatch.
double psnr(const ImageRgba8& a, const ImageRgba8& b);
// Largest absolute difference of any channel, alpha included.
int max_abs_diff(const ImageRgba8& a, const ImageRgba8& b);
// Mean SSIM of the luminance (mean of R, G, B), 8x8 windows at stride 4, the usual
// constants (K1 0.01, K2 0.03, L 255).
double ssim(const ImageRgba8& a, const ImageRgba8& b);

}  // namespace sepia
