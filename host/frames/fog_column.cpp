#include "fog_column.h"

#include <cmath>

namespace sepia {

Volume fog_column_volume() {
  Volume v(48, 48, 1024);
  v.name = "fog-column";
  for (int z = 0; z < v.nz; ++z) {
    for (int y = 0; y < v.ny; ++y) {
      for (int x = 0; x < v.nx; ++x) {
        const double r = std::hypot(x - 23.5, y - 23.5) / 24.0;
        const double d = r < 1.0 ? (1.0 - r) * (0.6 + 0.4 * std::sin(z * 0.05 + x * 0.2)) : 0.0;
        v.at(x, y, z) = static_cast<uint16_t>(std::lround(255.0 * d));
      }
    }
  }
  return v;
}

TransferFunction fog_column_transfer_function() {
  return make_piecewise_linear(
      {{0.0, {0.0, 0.0, 0.0, 0.0}}, {0.3, {0.9, 0.5, 0.2, 0.002}}, {1.0, {0.3, 0.6, 1.0, 0.006}}});
}

ImageRgba8 float_truth_sbp(const PreparedScene& scene, const FrameGeometry& g,
                           const RenderSettings& rs) {
  const ImageRgbaF whole = render_sbp_float(scene.classified, g, whole_volume(g.dims),
                                            scene.shading, shear_warp_options(rs, scene));
  return to_rgba8(quantize_sbp(whole, 16));
}

SbpAccuracy sbp_accuracy(const ImageRgba8& sbp8, const ImageRgba8& truth) {
  return {psnr(sbp8, truth), max_abs_diff(sbp8, truth)};
}

}  // namespace sepia
