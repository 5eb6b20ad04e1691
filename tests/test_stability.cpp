// Stability where methods are known to fail: the result stays within its stated bound,
// never NaN, never a crash. (Fidelity levels on the same edge cases: test_sc_stability.)
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "golden_blend.h"
#include "scene_render.h"

using namespace sepia;

namespace {

RenderSettings small(int size = 96) {
  RenderSettings rs;
  rs.image_width = rs.image_height = size;
  rs.threads = 1;
  return rs;
}

const PreparedScene& phantom() {
  static const PreparedScene s = prepare_builtin_scene("phantom", 48, small());
  return s;
}

bool finite(const ImageRgbaF& img) {
  for (const auto& p : img.px) {
    if (!std::isfinite(p.r) || !std::isfinite(p.g) || !std::isfinite(p.b) || !std::isfinite(p.a))
      return false;
  }
  return true;
}

// A volume of one value everywhere, with a grey transfer function of opacity `alpha`.
PreparedScene uniform_scene(int n, uint16_t value, double alpha) {
  Volume v(n, n, n);
  std::fill(v.data.begin(), v.data.end(), value);
  auto tf = make_piecewise_linear({{0.0, {0.8, 0.8, 0.8, alpha}}, {1.0, {0.8, 0.8, 0.8, alpha}}});
  return prepare_scene(std::move(v), tf, small());
}

}  // namespace

TEST_CASE("stability: views within 1e-9 degree of the 45-degree switch", "[stability]") {
  // Either side of the switch the principal axis differs, yet both images must match
  // the reference (35 dB, the float-mode bar) and each other.
  const RenderSettings rs = small();
  for (double yaw : {45.0, 135.0, 225.0, 315.0}) {
    const ViewParams a{yaw - 1e-9, 10.0}, b{yaw + 1e-9, 10.0};
    INFO("yaw " << yaw);
    CHECK(factorize(phantom(), a, rs).axis != factorize(phantom(), b, rs).axis);
    const ImageRgba8 ia = render_final(phantom(), a, rs), ib = render_final(phantom(), b, rs);
    const ImageRgba8 ref = reference_image(phantom(), ViewParams{yaw, 10.0}, rs);
    CHECK(psnr(ia, ref) > 35.0);
    CHECK(psnr(ib, ref) > 35.0);
    CHECK(psnr(ia, ib) > 35.0);
  }
  // And the pitch switch to the y axis, at exactly 45 degrees.
  const ImageRgba8 at = render_final(phantom(), ViewParams{0.0, 45.0}, rs);
  CHECK(psnr(at, reference_image(phantom(), ViewParams{0.0, 45.0}, rs)) > 35.0);
}

TEST_CASE("stability: opacities near 0 and near 1", "[stability]") {
  const RenderSettings rs = small(64);
  for (double alpha : {1e-6, 1e-3, 0.999, 1.0}) {
    INFO("opacity per unit length " << alpha);
    const PreparedScene s = uniform_scene(24, 200, alpha);
    const ViewParams view{30.0, 20.0};
    const FrameGeometry g = factorize(s, view, rs);
    const ImageRgbaF f =
        render_sbp_float(s.classified, g, whole_volume(g.dims), s.shading, shear_warp_options(rs));
    CHECK(finite(f));
    CHECK(psnr(render_final(s, view, rs), reference_image(s, view, rs)) > 35.0);
  }
}

TEST_CASE("stability: empty and fully opaque volumes", "[stability]") {
  const RenderSettings rs = small(64);
  const ViewParams view{30.0, 20.0};
  const PreparedScene empty = uniform_scene(16, 0, 0.0);
  const ImageRgba8 img = render_final(empty, view, rs);
  for (uint32_t p : img.px) REQUIRE(p == 0);
  const auto sbps = render_node_sbps(empty, view, {PartitionKind::Bricks, 8}, rs);
  for (const auto& s : sbps) {
    for (uint32_t p : s.px) REQUIRE(p == 0);
  }
  // Fully opaque: every ray stops at the first voxel, the image is the volume's skin.
  const PreparedScene opaque = uniform_scene(16, 255, 1.0);
  const ImageRgba8 o = render_final(opaque, view, rs);
  CHECK(psnr(o, reference_image(opaque, view, rs)) > 30.0);
  // Split into bricks: each node's rays terminate early on their own, which may add up to
  // (1 - threshold) of full scale (13 LSB at 0.95); without early termination, rounding.
  for (const double ert : {0.95, 1.0}) {
    RenderSettings r2 = rs;
    r2.early_termination = ert;
    std::vector<int> order;
    const auto parts = render_node_sbps(opaque, view, {PartitionKind::Bricks, 8}, r2, &order);
    const int bound = ert < 1.0 ? static_cast<int>(std::ceil((1.0 - ert) * 255)) + 2 : 4;
    INFO("early termination " << ert);
    CHECK(max_abs_diff(compose_front_to_back(parts, order),
                       render_node_sbps(opaque, view, {PartitionKind::Bricks, 1}, r2)[0]) <= bound);
  }
}

TEST_CASE("stability: many thin slabs and one-voxel subvolumes", "[stability]") {
  const RenderSettings rs = small(64);
  const ViewParams view{25.0, 15.0};
  const PreparedScene s = prepare_builtin_scene("phantom", 16, rs);
  const ImageRgba8 one = render_node_sbps(s, view, {PartitionKind::Slabs, 1}, rs)[0];
  // 16 slabs one voxel thick, and 16^3 / 512 = 8-voxel bricks down to 2x2x2, then a 4^3
  // volume in 64 one-voxel bricks.
  for (const PartitionSpec spec :
       {PartitionSpec{PartitionKind::Slabs, 16}, PartitionSpec{PartitionKind::Bricks, 512}}) {
    std::vector<int> order;
    const auto parts = render_node_sbps(s, view, spec, rs, &order);
    INFO(to_string(spec.kind) << " x " << spec.nodes);
    // Each extra stage may round once per channel: the bound grows with the depth.
    CHECK(max_abs_diff(compose_front_to_back(parts, order), one) <= 8);
  }
  const PreparedScene tiny = prepare_builtin_scene("phantom", 4, rs);
  std::vector<int> order;
  const auto voxels = render_node_sbps(tiny, view, {PartitionKind::Bricks, 64}, rs, &order);
  CHECK(max_abs_diff(compose_front_to_back(voxels, order),
                     render_node_sbps(tiny, view, {PartitionKind::Slabs, 1}, rs)[0]) <= 8);
}

TEST_CASE("stability: extreme zoom of the warp", "[stability]") {
  const RenderSettings rs = small(64);
  for (double zoom : {0.01, 0.1, 10.0, 200.0}) {
    INFO("zoom " << zoom);
    const ViewParams view{30.0, 20.0, zoom};
    const FrameGeometry g = factorize(phantom(), view, rs);
    const ImageRgbaF sbp = render_sbp_float(phantom().classified, g, whole_volume(g.dims),
                                            phantom().shading, shear_warp_options(rs));
    CHECK(finite(sbp));
    const ImageRgba8 img = render_final(phantom(), view, rs);
    CHECK(img.width == 64);
    CHECK(psnr(img, reference_image(phantom(), view, rs)) > 25.0);
  }
}

TEST_CASE("stability: 1024-stage accumulation at 8, 12 and 16 bits", "[stability]") {
  // 1024 layers of alpha ~ 1/256 each, composed front to back with the golden operator at
  // each width, against the exact float composition of the same quantized inputs. The
  // rounding error piles up stage after stage: measured here 36 LSB at 8 bits (it fails),
  // 2.2 LSB at 12 and 0.14 LSB at 16 (both in units of 8-bit output).
  std::mt19937 rng(5);
  const int stages = 1024;
  std::vector<double> alpha(stages), colour(stages);
  for (int i = 0; i < stages; ++i) {
    alpha[i] = (1 + rng() % 3) / 256.0;
    colour[i] = alpha[i] * (0.3 + 0.7 * (rng() % 1000) / 1000.0);
  }
  double exact_c = 0, exact_a = 0;
  for (int i = 0; i < stages; ++i) {
    exact_c += (1 - exact_a) * colour[i];
    exact_a += (1 - exact_a) * alpha[i];
  }
  auto error_in_8bit_lsb = [&](unsigned w) {
    const double m = golden::channel_max(w);
    uint64_t acc = 0;
    for (int i = 0; i < stages; ++i) {
      const auto a = static_cast<uint32_t>(std::lround(alpha[i] * m));
      const auto c = static_cast<uint32_t>(std::lround(colour[i] * m));
      acc = golden::over(acc, golden::pack(c, c, c, a, w), w);
    }
    return std::abs(golden::channel(acc, 0, w) / m - exact_c) * 255.0;
  };
  const double e8 = error_in_8bit_lsb(8), e12 = error_in_8bit_lsb(12), e16 = error_in_8bit_lsb(16);
  INFO("errors in 8-bit LSB: 8 bit " << e8 << ", 12 bit " << e12 << ", 16 bit " << e16);
  CHECK(std::isfinite(e8));
  CHECK(e16 < 1.0);
  CHECK(e12 < 4.0);
  CHECK(e8 > 8.0);  // the failure this guards against is real, and visible
}
