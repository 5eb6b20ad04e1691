#include "image_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <vector>

namespace sepia {
namespace {

void check_same(const ImageRgba8& a, const ImageRgba8& b) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("image metrics: sizes differ (" + std::to_string(a.width) + "x" +
                                std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                                std::to_string(b.height) + ")");
}

}  // namespace

double psnr(const ImageRgba8& a, const ImageRgba8& b) {
  check_same(a, b);
  double se = 0.0;
  for (size_t i = 0; i < a.px.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double d = static_cast<double>(channel8(a.px[i], c)) - channel8(b.px[i], c);
      se += d * d;
    }
  if (se == 0.0) return std::numeric_limits<double>::infinity();
  const double mse = se / (3.0 * static_cast<double>(a.px.size()));
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

int max_abs_diff(const ImageRgba8& a, const ImageRgba8& b) {
  check_same(a, b);
  int m = 0;
  for (size_t i = 0; i < a.px.size(); ++i)
    for (int c = 0; c < 4; ++c)
      m = std::max(m, std::abs(static_cast<int>(channel8(a.px[i], c)) -
                               static_cast<int>(channel8(b.px[i], c))));
  return m;
}

double ssim(const ImageRgba8& a, const ImageRgba8& b) {
  check_same(a, b);
  auto lum = [](const ImageRgba8& im) {
    std::vector<double> l(im.px.size());
    for (size_t i = 0; i < l.size(); ++i)
      l[i] = (channel8(im.px[i], 0) + channel8(im.px[i], 1) + channel8(im.px[i], 2)) / 3.0;
    return l;
  };
  const auto la = lum(a), lb = lum(b);
  const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
  double sum = 0.0;
  int n = 0;
  for (int y = 0; y + 8 <= a.height; y += 4)
    for (int x = 0; x + 8 <= a.width; x += 4) {
      double ma = 0, mb = 0, va = 0, vb = 0, cov = 0;
      for (int dy = 0; dy < 8; ++dy)
        for (int dx = 0; dx < 8; ++dx) {
          const size_t i = static_cast<size_t>(y + dy) * a.width + x + dx;
          ma += la[i];
          mb += lb[i];
        }
      ma /= 64;
      mb /= 64;
      for (int dy = 0; dy < 8; ++dy)
        for (int dx = 0; dx < 8; ++dx) {
          const size_t i = static_cast<size_t>(y + dy) * a.width + x + dx;
          va += (la[i] - ma) * (la[i] - ma);
          vb += (lb[i] - mb) * (lb[i] - mb);
          cov += (la[i] - ma) * (lb[i] - mb);
        }
      va /= 63;
      vb /= 63;
      cov /= 63;
      sum += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
      ++n;
    }
  return n ? sum / n : 1.0;
}

}  // namespace sepia
