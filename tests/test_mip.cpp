// MIP and MINIP (shear_warp_renderer.h's Composite): per-channel maximum / minimum of the
// ray's samples, composed on the boards with golden::BlendOp::kMax / kMin.
//
// Asserted:
// - Partition: for 2, 7 and 8 slabs and bricks, float and fixed mode, views near principal-
//   axis switches, with and without supersampling, the node SBPs composed with
//   golden::blend(kMax / kMin) are bit-identical to the one-volume SBP. Reason: every
//   sample belongs to exactly one node and is computed from the same voxels and weights,
//   and the 8-bit rounding of each node's SBP is monotone, so it commutes with max and min.
// - Order: any permutation of the nodes gives the same SBP bit for bit.
// - Reference: the final image against the float64 reference (same samples, exact
//   arithmetic, no base plane, no warp) above kMinDb PSNR (see the case for the measured
//   figures).
// - A uniform cube's closed form; empty rays; early termination and skipping change
//   nothing; the minip threshold; the frame path's crops.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <random>

#include "scene_render.h"
#include "volume_frames.h"

using namespace sepia;

namespace {

const PreparedScene& phantom_scene(bool shading) {
  static const PreparedScene lit = prepare_builtin_scene("phantom", 48, RenderSettings{});
  static const PreparedScene unlit = [] {
    RenderSettings rs;
    rs.shading = false;
    return prepare_builtin_scene("phantom", 48, rs);
  }();
  return shading ? lit : unlit;
}

const char* name(RenderMode m) { return m == RenderMode::Float ? "float" : "fixed"; }

// pixels of the SBP that some sample reached (not the identity)
size_t covered(const ImageRgba8& sbp, Composite c) {
  return static_cast<size_t>(std::count_if(sbp.px.begin(), sbp.px.end(),
                                           [&](uint32_t p) { return p != composite_identity(c); }));
}

}  // namespace

TEST_CASE("mip, minip: N nodes composed with max / min equal 1 node bit for bit", "[mip]") {
  // within 0.6 degrees of principal-axis switches, and oblique
  const ViewParams views[] = {{0, 0},       {30, 20},    {44.6, 5},  {45.4, 5},
                              {134.5, -30}, {200, 44.4}, {290, -60}, {315.3, 44.7}};
  for (Composite comp : {Composite::Mip, Composite::Minip})
    for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed})
      for (int ss : {1, 2}) {
        RenderSettings rs;
        rs.mode = mode;
        rs.composite = comp;
        rs.supersample = ss;
        const PreparedScene& scene = phantom_scene(true);
        for (const ViewParams& view : views) {
          if (ss == 2 && view.yaw_deg > 100) continue;  // supersampling: fewer views (time)
          const FrameGeometry g = factorize(scene, view, rs);
          const ImageRgba8 whole = render_sbp(scene.classified, g, whole_volume(g.dims),
                                              scene.shading, shear_warp_options(rs));
          REQUIRE(covered(whole, comp) > whole.px.size() / 8);  // the test sees something
          for (PartitionKind kind : {PartitionKind::Slabs, PartitionKind::Bricks})
            for (int n : {1, 2, 7, 8}) {
              std::vector<int> order;
              const auto sbps = render_node_sbps(scene, view, {kind, n}, rs, &order);
              const ImageRgba8 composed = compose_sbps(sbps, order, comp);
              INFO(to_string(comp) << " " << name(mode) << " ss " << ss << " view " << view.yaw_deg
                                   << "," << view.pitch_deg << " " << to_string(kind) << " " << n);
              CHECK(max_abs_diff(composed, whole) == 0);
              CHECK(composed.px == whole.px);  // the identity 0xFFFFFFFF included
            }
        }
      }
}

TEST_CASE("mip, minip: the order of composition does not matter", "[mip]") {
  const PreparedScene& scene = phantom_scene(true);
  std::mt19937 rng(11);
  for (Composite comp : {Composite::Mip, Composite::Minip})
    for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed}) {
      RenderSettings rs;
      rs.mode = mode;
      rs.composite = comp;
      const ViewParams view{60, 25};
      std::vector<int> order;
      const auto sbps = render_node_sbps(scene, view, {PartitionKind::Bricks, 7}, rs, &order);
      const ImageRgba8 first = compose_sbps(sbps, order, comp);
      std::vector<int> reversed(order.rbegin(), order.rend());
      CHECK(compose_sbps(sbps, reversed, comp).px == first.px);
      std::vector<int> perm = order;
      for (int t = 0; t < 20; ++t) {
        std::shuffle(perm.begin(), perm.end(), rng);
        INFO(to_string(comp) << " " << name(mode) << " permutation " << t);
        CHECK(compose_sbps(sbps, perm, comp).px == first.px);
      }
      // a brick's part is not already everything: composition does some work
      size_t differing = 0;
      for (const auto& s : sbps) differing += s.px == first.px ? 0 : 1;
      CHECK(differing == sbps.size());
    }
  // over, for contrast, does depend on the order
  RenderSettings rs;
  std::vector<int> order;
  const auto sbps = render_node_sbps(scene, {60, 25}, {PartitionKind::Bricks, 7}, rs, &order);
  std::vector<int> reversed(order.rbegin(), order.rend());
  CHECK(compose_sbps(sbps, order, Composite::Over).px !=
        compose_sbps(sbps, reversed, Composite::Over).px);
}

TEST_CASE("mip, minip: final image against the float64 reference", "[mip][reference]") {
  // The differences are the 12-bit voxels, the 8-bit SBP and the bilinear 2D warp of the
  // SBP (the reference samples each image pixel's own ray), largest at silhouettes.
  // Measured (build/tests/test_mip "[reference]" -s, the INFO lines), phantom 48^3 at
  // 256x256: mip 49.7-50.7 dB, minip 53.6-58.4 dB, both modes, shading off and on; the
  // error is 9-25 dB below the image itself (the PSNR of the reference against black).
  const double min_db = 45.0;        // mip and minip
  const double min_margin_db = 8.0;  // error below the image's own energy
  const ViewParams views[] = {{30, 20}, {44.6, 5}, {135.5, -44.5}};
  for (bool shading : {false, true})
    for (Composite comp : {Composite::Mip, Composite::Minip})
      for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed}) {
        RenderSettings rs;
        rs.mode = mode;
        rs.composite = comp;
        rs.shading = shading;
        const PreparedScene& scene = phantom_scene(shading);
        for (const ViewParams& view : views) {
          const ImageRgba8 img = render_final(scene, view, rs);
          const ImageRgba8 ref = reference_image(scene, view, rs);
          const double db = psnr(img, ref);
          const double db_black = psnr(ImageRgba8(img.width, img.height), ref);
          INFO(to_string(comp) << " " << name(mode) << " shading " << shading << " view "
                               << view.yaw_deg << "," << view.pitch_deg << ": " << db
                               << " dB (reference vs black " << db_black << " dB), max "
                               << max_abs_diff(img, ref));
          CHECK(db >= min_db + (comp == Composite::Minip ? 5.0 : 0.0));
          CHECK(db - db_black >= min_margin_db);
        }
      }
}

TEST_CASE("mip, minip: base plane against the float64 reference's base plane", "[mip][reference]") {
  // The same samples in exact arithmetic (reference_sbp): what is left is the renderer's
  // 12-bit voxels (and 8-bit weights in fixed mode) and the 8-bit SBP. Minip also flips
  // where a sample's alpha is within that rounding of the threshold.
  // Measured (build/tests/test_mip "[reference]" -s, the INFO lines): mip at most 2 LSB
  // on any channel of any pixel, 1 pixel of 5609 above 1 LSB; minip at most 15 of 5609
  // pixels above 1 LSB (threshold flips; in fixed mode one silhouette pixel flips between
  // no sample and a sample), 66-76 dB except that view's 37.6 dB.
  // Asserted: mip max 2 LSB and at most 0.1% of pixels above 1 LSB; minip at most 0.5% of
  // pixels above 1 LSB and 35 dB.
  const ViewParams views[] = {{30, 20}, {44.6, 5}, {135.5, -44.5}};
  for (bool shading : {false, true})
    for (Composite comp : {Composite::Mip, Composite::Minip})
      for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed}) {
        RenderSettings rs;
        rs.mode = mode;
        rs.composite = comp;
        const PreparedScene& scene = phantom_scene(shading);
        for (const ViewParams& view : views) {
          const FrameGeometry g = factorize(scene, view, rs);
          const ImageRgba8 sbp = render_sbp(scene.classified, g, whole_volume(g.dims),
                                            scene.shading, shear_warp_options(rs));
          ReferenceOptions ro;
          ro.composite = comp;
          ro.minip_threshold = rs.minip_threshold;
          const ImageRgba8 ref =
              to_rgba8(reference_sbp(scene.volume, scene.tf, scene.shading, g, ro));
          int max = 0;
          size_t over1 = 0;
          for (size_t i = 0; i < sbp.px.size(); ++i) {
            int d = 0;
            for (int c = 0; c < 4; ++c)
              d = std::max(d, std::abs(static_cast<int>(channel8(sbp.px[i], c)) -
                                       static_cast<int>(channel8(ref.px[i], c))));
            max = std::max(max, d);
            over1 += d > 1 ? 1 : 0;
          }
          const double db = psnr(sbp, ref);
          INFO("sbp " << to_string(comp) << " " << name(mode) << " shading " << shading << " view "
                      << view.yaw_deg << "," << view.pitch_deg << ": " << db << " dB, max " << max
                      << ", pixels > 1 LSB " << over1 << " of " << sbp.px.size() << ", covered "
                      << covered(sbp, comp));
          if (comp == Composite::Mip) {
            CHECK(max <= 2);
            CHECK(over1 * 1000 <= sbp.px.size());
          } else {
            CHECK(over1 * 200 <= sbp.px.size());
            CHECK(db >= 35.0);
          }
          CHECK(covered(sbp, comp) > sbp.px.size() / 4);
        }
      }
}

TEST_CASE("mip, minip: a uniform cube's closed form", "[mip][reference]") {
  // 16^3 of one value, colour (1, 0.5, 0.25), opacity a, shading off: every sample of the
  // central ray is inside, (a, a/2, a/4, a) premultiplied, with no opacity correction
  // (over would give 1 - (1 - a)^(16 d)).
  constexpr double kA = 0.3;
  Volume v(16, 16, 16, 12);
  std::fill(v.data.begin(), v.data.end(), uint16_t{4095});
  RenderSettings rs;
  rs.shading = false;
  const PreparedScene s =
      prepare_scene(std::move(v), make_piecewise_linear({{0.0, {1.0, 0.5, 0.25, kA}}}), rs);
  const double a12 = std::lround(kA * 4095.0) / 4095.0;  // 12-bit classified opacity
  for (Composite comp : {Composite::Mip, Composite::Minip})
    for (double yaw : {0.0, 30.0}) {
      RenderSettings r = rs;
      r.composite = comp;
      const FrameGeometry g = factorize(s, {yaw, 0.0}, r);
      const ImageRgbaF sbp =
          render_sbp_float(s.classified, g, whole_volume(g.dims), s.shading, shear_warp_options(r));
      const int u = static_cast<int>(std::lround(7.5 + g.shear_i * 7.5 + g.trans_i));
      const int w = static_cast<int>(std::lround(7.5 + g.shear_j * 7.5 + g.trans_j));
      INFO(to_string(comp) << " yaw " << yaw);
      const glm::vec4 p = sbp.at(u, w);
      CHECK(p.a == Approx(a12).margin(1e-6));
      CHECK(p.r == Approx(a12).margin(1e-6));
      CHECK(p.g == Approx(0.5 * a12).margin(1e-3));
      CHECK(p.b == Approx(0.25 * a12).margin(1e-3));
      ReferenceOptions ro;
      ro.composite = comp;
      const ImageRgbaF ref = reference_render(s.volume, s.tf, s.shading, {yaw, 0.0}, 64, 64, ro);
      CHECK(ref.at(32, 32).a == Approx(kA).margin(1e-6));
      CHECK(ref.at(32, 32).b == Approx(0.25 * kA).margin(1e-6));
      CHECK(ref.at(0, 0) == glm::vec4(0.0f));  // a ray that misses the cube
    }
}

TEST_CASE("mip, minip: empty rays, and switches that must not change the image", "[mip]") {
  const PreparedScene& scene = phantom_scene(true);
  const ViewParams view{37, 28};
  for (Composite comp : {Composite::Mip, Composite::Minip})
    for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed}) {
      INFO(to_string(comp) << " " << name(mode));
      RenderSettings rs;
      rs.mode = mode;
      rs.composite = comp;
      rs.early_termination = 1.0;
      const FrameGeometry g = factorize(scene, view, rs);
      auto render = [&](const RenderSettings& r) {
        ShearWarpOptions o = shear_warp_options(r);
        return render_sbp(scene.classified, g, whole_volume(g.dims), scene.shading, o);
      };
      const ImageRgba8 base = render(rs);
      // the SBP's corner sees no voxel: the identity; finished, transparent
      CHECK(base.at(0, 0) == composite_identity(comp));
      ImageRgba8 fin = base;
      finish_sbp(fin, comp);
      CHECK(fin.at(0, 0) == 0u);
      CHECK(render_final(scene, view, rs).at(0, 0) == 0u);
      RenderSettings r = rs;
      r.early_termination = 0.3;  // not for extrema: every sample counts
      CHECK(render(r).px == base.px);
      r = rs;
      r.empty_space_skipping = false;
      CHECK(render(r).px == base.px);
      r = rs;
      r.threads = 1;
      CHECK(render(r).px == base.px);
      ShearWarpOptions o = shear_warp_options(rs);
      o.simd = true;
      CHECK(render_sbp(scene.classified, g, whole_volume(g.dims), scene.shading, o).px == base.px);
    }
  // over, for contrast: early termination at 0.3 does change it
  RenderSettings rs;
  rs.early_termination = 1.0;
  const FrameGeometry g = factorize(scene, view, rs);
  ShearWarpOptions o = shear_warp_options(rs);
  const ImageRgba8 full = render_sbp(scene.classified, g, whole_volume(g.dims), scene.shading, o);
  o.early_termination = 0.3;
  CHECK(render_sbp(scene.classified, g, whole_volume(g.dims), scene.shading, o).px != full.px);
}

TEST_CASE("minip: the threshold selects the samples", "[mip]") {
  const PreparedScene& scene = phantom_scene(true);
  RenderSettings rs;
  rs.composite = Composite::Minip;
  const FrameGeometry g = factorize(scene, {20, 10}, rs);
  auto render = [&](double t) {
    ShearWarpOptions o = shear_warp_options(rs);
    o.minip_threshold = t;
    return render_sbp(scene.classified, g, whole_volume(g.dims), scene.shading, o);
  };
  const ImageRgba8 t0 = render(0.0), t2 = render(0.02), t99 = render(0.99);
  size_t darker = 0;
  for (size_t i = 0; i < t0.px.size(); ++i) {
    // fewer samples can only raise the minimum
    for (int c = 0; c < 4; ++c) CHECK(channel8(t0.px[i], c) <= channel8(t2.px[i], c));
    darker += t0.px[i] != t2.px[i] ? 1 : 0;
  }
  CHECK(darker > t0.px.size() / 10);           // the faint fringe samples count at threshold 0
  CHECK(covered(t99, Composite::Minip) == 0);  // no sample is that opaque in the phantom
  CHECK_THROWS_AS(render(1.5), std::invalid_argument);
  CHECK_THROWS_AS(render(-0.1), std::invalid_argument);
}

TEST_CASE("mip, minip: the frame path's cropped base planes compose to the one-volume SBP",
          "[mip]") {
  const PreparedScene& scene = phantom_scene(true);
  for (Composite comp : {Composite::Mip, Composite::Minip}) {
    RenderSettings rs;
    rs.composite = comp;
    const Partition p = make_partition(scene.volume.dims(), {PartitionKind::Bricks, 7});
    const ViewParams view{75, -35};
    const VolumeFrame vf = render_volume_frame(scene, p, view, 0, rs, 32);
    CHECK(vf.composite == comp);
    const FrameGeometry& g = vf.geometry;
    const ImageRgba8 whole = render_sbp(scene.classified, g, whole_volume(g.dims), scene.shading,
                                        shear_warp_options(rs));
    // as the boards: start at the identity; each node's crop blended with board_op, pixels
    // outside a crop left as they are; any order
    for (bool reverse : {false, true}) {
      ImageRgba8 acc(g.sbp_width, g.sbp_height, composite_identity(comp));
      size_t cropped = 0;
      for (size_t q = 0; q < vf.scene.nodes.size(); ++q) {
        const NodeBasePlane& bp = vf.scene.nodes[reverse ? vf.scene.nodes.size() - 1 - q : q];
        cropped += bp.img.px.size();
        for (int y = 0; y < bp.img.height; ++y)
          for (int x = 0; x < bp.img.width; ++x) {
            uint32_t& d = acc.at(bp.x0 + x, bp.y0 + y);
            d = static_cast<uint32_t>(golden::blend(board_op(comp), bp.img.at(x, y), d, 8));
          }
      }
      INFO(to_string(comp) << (reverse ? " reversed" : ""));
      CHECK(acc.px == whole.px);
      // the crops leave pixels out (for minip: those at the identity, not the transparent)
      CHECK(cropped < vf.scene.nodes.size() * whole.px.size() / 2);
    }
  }
}

TEST_CASE("compositing modes: names, board operators, bad input", "[mip]") {
  CHECK(parse_composite("mip") == Composite::Mip);
  CHECK(parse_composite("minip") == Composite::Minip);
  CHECK(parse_composite("over") == Composite::Over);
  CHECK_THROWS_WITH(parse_composite("max"), Catch::Contains("over, mip, minip"));
  CHECK(board_op(Composite::Over) == golden::BlendOp::kOver);
  CHECK(board_op(Composite::Mip) == golden::BlendOp::kMax);
  CHECK(board_op(Composite::Minip) == golden::BlendOp::kMin);
  CHECK(composite_identity(Composite::Mip) == 0u);
  CHECK(composite_identity(Composite::Minip) == 0xFFFFFFFFu);
  const ImageRgba8 a(2, 1, pack_rgba8(10, 20, 30, 40)), b(2, 1, pack_rgba8(5, 25, 30, 50));
  CHECK(compose_sbps({a, b}, {}, Composite::Mip).px[0] == pack_rgba8(10, 25, 30, 50));
  CHECK(compose_sbps({a, b}, {}, Composite::Minip).px[0] == pack_rgba8(5, 20, 30, 40));
  CHECK_THROWS_AS(compose_sbps({a, ImageRgba8(3, 1)}, {}, Composite::Mip), std::invalid_argument);
  CHECK_THROWS_AS(compose_sbps({a}, {1}, Composite::Minip), std::invalid_argument);
  CHECK_THROWS_AS(compose_sbps({}, {}, Composite::Mip), std::invalid_argument);
  CHECK_THROWS_AS(reference_sbp(Volume(4, 4, 4, 8), TransferFunction{}, ShadingParams{},
                                factorize(glm::ivec3(4), glm::dvec3(1), {0, 0}, 16, 16), {}),
                  std::invalid_argument);
}

TEST_CASE("mip, minip on a real MRI scan (brainsmall.den): 7 bricks = 1 node, and the reference",
          "[mip][reference]") {
  const char* path = "/usr/share/doc/libvolpack1-dev/examples/brainsmall.den";
  REQUIRE(std::filesystem::exists(path));
  RenderSettings rs;
  rs.image_width = rs.image_height = 128;
  rs.shading = false;  // MIP is usually looked at unlit
  const PreparedScene scene =
      prepare_scene(load_volume(path), default_transfer_function("brainsmall"), rs);
  // Measured (build/tests/test_mip "[reference]" -s, the INFO lines), 128x128: partition
  // bit-identical; SBP against reference_sbp: mip at most 1-2 LSB, minip a few threshold
  // flips; final image against the reference: mip 36.5-38.8 dB, minip 36.3-37.1 dB. The
  // final-image error is the warp: this transfer function makes the head nearly binary
  // (opacity 1 above 24/255), so a mip image is a white disc whose edge the bilinear
  // warp of the SBP resamples, and a minip image is the fringe's thresholded minimum,
  // which varies from ray to ray. Asserted: 35 dB, and the SBP bounds of the phantom.
  for (Composite comp : {Composite::Mip, Composite::Minip})
    for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed})
      for (const ViewParams& view : {ViewParams{30, 45}, ViewParams{-60, 45}}) {
        RenderSettings r = rs;
        r.composite = comp;
        r.mode = mode;
        const FrameGeometry g = factorize(scene, view, r);
        const ImageRgba8 whole = render_sbp(scene.classified, g, whole_volume(g.dims),
                                            scene.shading, shear_warp_options(r));
        std::vector<int> order;
        const auto sbps = render_node_sbps(scene, view, {PartitionKind::Bricks, 7}, r, &order);
        INFO("brainsmall " << to_string(comp) << " " << name(mode) << " view " << view.yaw_deg
                           << "," << view.pitch_deg);
        CHECK(compose_sbps(sbps, order, comp).px == whole.px);
        CHECK(covered(whole, comp) > whole.px.size() / 5);
        if (mode == RenderMode::Fixed) continue;  // the reference: float mode (time)
        ReferenceOptions ro;
        ro.composite = comp;
        ro.minip_threshold = r.minip_threshold;
        const ImageRgba8 ref_sbp =
            to_rgba8(reference_sbp(scene.volume, scene.tf, scene.shading, g, ro));
        size_t over1 = 0;
        for (size_t i = 0; i < whole.px.size(); ++i)
          for (int c = 0; c < 4; ++c)
            if (std::abs(static_cast<int>(channel8(whole.px[i], c)) -
                         static_cast<int>(channel8(ref_sbp.px[i], c))) > 1) {
              ++over1;
              break;
            }
        const ImageRgba8 img = render_final(scene, view, r);
        const ImageRgba8 ref = reference_image(scene, view, r);
        const double db = psnr(img, ref);
        INFO("final " << db << " dB (reference vs black "
                      << psnr(ImageRgba8(img.width, img.height), ref) << " dB), max "
                      << max_abs_diff(img, ref) << "; SBP: max " << max_abs_diff(whole, ref_sbp)
                      << ", pixels > 1 LSB " << over1 << " of " << whole.px.size());
        CHECK(db >= 35.0);
        CHECK(over1 * (comp == Composite::Mip ? 1000 : 200) <= whole.px.size());
      }
}
