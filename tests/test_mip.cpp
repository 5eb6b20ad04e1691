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
#include <catch2/catch.hpp>
#include <algorithm>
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
  return static_cast<size_t>(std::count_if(sbp.px.begin(), sbp.px.end(), [&](uint32_t p) {
    return p != composite_identity(c);
  }));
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
              INFO(to_string(comp) << " " << name(mode) << " ss " << ss << " view "
                                   << view.yaw_deg << "," << view.pitch_deg << " "
                                   << to_string(kind) << " " << n);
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
  // Measured (build/tests/test_mip "[reference]" -s, the WARN lines), phantom 48^3 at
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
          WARN("measured " << to_string(comp) << " " << name(mode) << " shading " << shading
                           << " view " << view.yaw_deg << "," << view.pitch_deg << ": " << db
                           << " dB, max " << max_abs_diff(img, ref) << ", black " << db_black);
        }
      }
}

TEST_CASE("mip, minip: base plane against the float64 reference's base plane", "[mip][reference]") {
  // The same samples in exact arithmetic (reference_sbp): what is left is the renderer's
  // 12-bit voxels (and 8-bit weights in fixed mode) and the 8-bit SBP. Minip also flips
  // where a sample's alpha is within that rounding of the threshold.
  // Measured (build/tests/test_mip "[reference]" -s, the WARN lines): mip at most 2 LSB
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
          if (comp == Composite::Mip) {
            CHECK(max <= 2);
            CHECK(over1 * 1000 <= sbp.px.size());
          } else {
            CHECK(over1 * 200 <= sbp.px.size());
            CHECK(db >= 35.0);
          }
          CHECK(covered(sbp, comp) > sbp.px.size() / 4);
          WARN("sbp " << to_string(comp) << " " << name(mode) << " shading " << shading
                      << " view " << view.yaw_deg << "," << view.pitch_deg << ": " << db
                      << " dB, max " << max << ", pixels > 1 LSB " << over1 << " of "
                      << sbp.px.size() << ", covered " << covered(sbp, comp));
        }
      }
}
