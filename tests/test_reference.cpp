// The float64 reference and the shear-warp renderer on a case with a closed-form answer,
// plus the image metrics and the 2D warp.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "scene_render.h"

using namespace sepia;

namespace {

// A 16^3 cube of one scalar, constant colour (1, 0.5, 0.25) and opacity a per unit
// length, shading off: along an axis-aligned ray through its middle the field is a over
// [0, 15] and ramps linearly to 0 at -1 and 16 (trilinear on the zero-padded grid).
constexpr int kN = 16;
constexpr double kA = 0.1;

PreparedScene cube_scene() {
  Volume v(kN, kN, kN, 12);
  std::fill(v.data.begin(), v.data.end(), uint16_t{4095});
  TransferFunction tf = make_piecewise_linear({{0.0, {1.0, 0.5, 0.25, kA}}});
  RenderSettings rs;
  rs.shading = false;
  return prepare_scene(std::move(v), tf, rs);
}

double expected_cube_alpha() {
  // 1 - exp(integral of ln(1 - a(z)) dz), by a fine midpoint rule
  double integral = (kN - 1) * std::log(1.0 - kA);
  const int steps = 100000;
  for (int s = 0; s < steps; ++s) {
    const double t = (s + 0.5) / steps;  // ramp position in (0, 1)
    integral += 2.0 * std::log(1.0 - kA * t) / steps;
  }
  return 1.0 - std::exp(integral);
}

}  // namespace

TEST_CASE("reference ray caster: closed form through a uniform cube", "[reference]") {
  const PreparedScene s = cube_scene();
  ReferenceOptions ro;
  const ImageRgbaF img = reference_render(s.volume, s.tf, s.shading, {0, 0}, 64, 64, ro);
  const glm::vec4 p = img.at(32, 32);  // pixel centre on the cube's axis
  const double a = expected_cube_alpha();
  CHECK(p.a == Approx(a).margin(1e-4));
  CHECK(p.r == Approx(a).margin(1e-4));
  CHECK(p.g == Approx(0.5 * a).margin(1e-4));
  CHECK(p.b == Approx(0.25 * a).margin(1e-4));
  CHECK(img.at(0, 0).a == 0.0f);  // outside the cube
}

TEST_CASE("shear-warp: one sample per slice, opacity corrected for the slice distance",
          "[reference][shear_warp]") {
  const PreparedScene s = cube_scene();
  RenderSettings rs;
  rs.shading = false;
  rs.early_termination = 1.0;
  const double a12 = std::lround(kA * 4095.0) / 4095.0;  // 12-bit classified opacity
  for (double yaw : {0.0, 30.0}) {
    const FrameGeometry g = factorize(s, {yaw, 0.0}, rs);
    const ImageRgbaF sbp =
        render_sbp_float(s.classified, g, whole_volume(g.dims), s.shading, shear_warp_options(rs));
    // the base-plane pixel whose ray crosses slice k = 7.5 at the cube's centre
    const double kc = 7.5;
    const int u = static_cast<int>(std::lround(7.5 + g.shear_i * kc + g.trans_i));
    const int v = static_cast<int>(std::lround(7.5 + g.shear_j * kc + g.trans_j));
    const double len = g.slice_distance;
    CHECK(len == Approx(1.0 / std::cos(glm::radians(yaw))));
    const double expected = 1.0 - std::pow(1.0 - a12, kN * len);
    INFO("yaw " << yaw << " pixel " << u << "," << v);
    CHECK(sbp.at(u, v).a == Approx(expected).margin(2e-3));
    CHECK(sbp.at(u, v).g == Approx(0.5 * expected).margin(4e-3));
  }
}

TEST_CASE("image metrics", "[metrics]") {
  ImageRgba8 a(16, 8, pack_rgba8(10, 20, 30, 255));
  ImageRgba8 b = a;
  CHECK(std::isinf(psnr(a, b)));
  CHECK(max_abs_diff(a, b) == 0);
  CHECK(ssim(a, b) == Approx(1.0));
  b.at(3, 3) = pack_rgba8(10 + 51, 20, 30, 255);  // one channel of one pixel off by 51
  const double mse = 51.0 * 51.0 / (3.0 * 16 * 8);
  CHECK(psnr(a, b) == Approx(10.0 * std::log10(255.0 * 255.0 / mse)));
  CHECK(max_abs_diff(a, b) == 51);
  CHECK(ssim(a, b) < 1.0);
  CHECK_THROWS_AS(psnr(a, ImageRgba8(8, 8)), std::invalid_argument);
}

// The warp's pixel placement to a fraction of a pixel: a smooth blob (so that resampling
// keeps its centroid) lands with its centroid where the factorization's warp sends the
// blob's centroid. Output pixel (x, y) is the image point (x + 0.5, y + 0.5) scaled by
// image size / output size. A half-pixel shift of the warp (0.5 output pixel, or 0.5 SBP
// pixel) is well outside the 0.1-pixel bar; measured error under 0.02 pixel.
TEST_CASE("2D warp puts a base-plane pixel where the factorization says", "[warp]") {
  const glm::ivec3 dims(20, 24, 28);
  for (const ViewParams& view : {ViewParams{0, 0}, ViewParams{37, -21}, ViewParams{120, 60}})
    for (int out_size : {96, 64}) {
      const FrameGeometry g = factorize(dims, glm::dvec3(1.0), view, 96, 96);
      ImageRgba8 sbp(g.sbp_width, g.sbp_height);
      const int u = g.sbp_width / 2, v = g.sbp_height / 2;
      double sum = 0, su = 0, sv = 0;
      for (int j = -6; j <= 6; ++j)
        for (int i = -6; i <= 6; ++i) {
          const uint32_t a =
              static_cast<uint32_t>(std::lround(255.0 * std::exp(-(i * i + j * j) / 8.0)));
          sbp.at(u + i, v + j) = pack_rgba8(a * 4 / 5, a / 2, a / 4, a);
          sum += a;
          su += a * (u + i);
          sv += a * (v + j);
        }
      const ImageRgba8 out = warp_to_final(sbp, g, out_size, out_size);
      // where the warp sends the blob's centroid, in output pixels
      const glm::dvec3 p = g.warp * glm::dvec3(su / sum, sv / sum, 1.0);
      const double px = p.x * out_size / g.image_width, py = p.y * out_size / g.image_height;
      double w = 0, cx = 0, cy = 0;
      for (int y = 0; y < out_size; ++y)
        for (int x = 0; x < out_size; ++x) {
          const double a = channel8(out.at(x, y), 3);
          w += a;
          cx += a * (x + 0.5);
          cy += a * (y + 0.5);
        }
      REQUIRE(w > 0);
      cx /= w;
      cy /= w;
      INFO("view " << view.yaw_deg << "," << view.pitch_deg << " at " << out_size << ": centroid "
                   << cx << "," << cy << ", expected " << px << "," << py);
      CHECK(std::abs(cx - px) <= 0.1);
      CHECK(std::abs(cy - py) <= 0.1);
      // premultiplied stays premultiplied
      for (uint32_t q : out.px)
        for (int c = 0; c < 3; ++c) REQUIRE(channel8(q, c) <= channel8(q, 3));
    }
}
